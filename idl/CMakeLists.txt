# IDL topic types: idlc generates C from every .idl here, compiled once into the static
# library tvmpc_msgs. Generated headers are included as "idl/<file>.h" (e.g. "idl/low_level.h");
# C++ code normally includes "common/dds/messages.hpp" instead.
set(tvmpc_idl_files
  ${CMAKE_CURRENT_SOURCE_DIR}/low_level.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/body_state.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/mpc_plan.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/high_cmd.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/terrain.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/ground_truth.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/sim_control.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/estop.idl)

# idlc_generate makes an INTERFACE target carrying the generated sources; linking it PRIVATE
# into one static library compiles them exactly once.
idlc_generate(TARGET tvmpc_msgs_generated FILES ${tvmpc_idl_files} DEFAULT_EXTENSIBILITY final)

add_library(tvmpc_msgs STATIC)
target_link_libraries(tvmpc_msgs PRIVATE tvmpc_msgs_generated PUBLIC CycloneDDS::ddsc)
target_include_directories(tvmpc_msgs PUBLIC ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR})

#pragma once
// Builds the Simbody integrator named by the simulator config (integrator.method, .accuracy,
// .fixed_step_s, .max_step_s, .initial_step_s); docs/simulator.md, "Time", lists the choices.
#include <memory>
#include <string>

#include "sim_bridge/sim_config.hpp"

namespace SimTK {
class Integrator;
class System;
}  // namespace SimTK

namespace tvmpc::sim {

// Config name of a method ("cpodes", "semi_explicit_euler2", ...), as in the YAML.
std::string IntegratorMethodName(IntegratorMethod method);

// True for the methods that can only run at a fixed step (semi_explicit_euler) and false for the
// ones that cannot (cpodes); the others run error-controlled or, with fixed_step_s > 0, fixed.
bool RequiresFixedStep(IntegratorMethod method);
bool SupportsFixedStep(IntegratorMethod method);

// The method called `name` in the YAML; false if there is none.
bool IntegratorMethodFromName(const std::string& name, IntegratorMethod* method);

// What is wrong with the combination (method, fixed_step_s) for ticks of tick_s, as "expected ..." text for a
// config error; empty when it is fine. A fixed step must suit the method and divide the tick into a whole
// number of steps (every tick then ends on a step boundary).
std::string IntegratorConfigProblem(const IntegratorConfig& config, double tick_s);

// "METHOD[:FIXED_STEP_S[:ACCURACY[:implicit|explicit]]]" (e.g. "cpodes", "semi_explicit_euler:1e-4",
// "semi_explicit_euler:1e-4::explicit") applied over *config: the last part sets implicit_contact_damping, an
// empty ACCURACY keeps the config's. False with *error set when the text or the resulting combination is bad.
bool ParseIntegratorSpec(const std::string& spec, double tick_s, IntegratorConfig* config, std::string* error);

// Throws std::invalid_argument for a combination the config loader should have refused.
std::unique_ptr<SimTK::Integrator> MakeIntegrator(const SimTK::System& system, const IntegratorConfig& config);

}  // namespace tvmpc::sim

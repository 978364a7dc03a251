#pragma once
// Move-only owner of one Cyclone entity handle; deletes it on destruction.
// Deleting a participant also deletes its children (topics, readers, writers, conditions);
// a child deleted afterwards by its own owner is a harmless no-op.

#include <utility>

#include <dds/dds.h>

namespace tvmpc::dds {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { Reset(); }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }

  // The raw handle (0 when moved-from or empty), for calls the wrapper does not cover.
  dds_entity_t handle() const { return handle_; }
  bool valid() const { return handle_ > 0; }

 private:
  void Reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

  dds_entity_t handle_ = 0;
};

}  // namespace tvmpc::dds

#pragma once
// A typed topic. T is an idlc-generated struct with a MessageTraits<T> specialisation
// (common/dds/messages.hpp).

#include <string>
#include <type_traits>

#include "common/dds/entity.hpp"
#include "common/dds/error.hpp"
#include "common/dds/messages.hpp"
#include "common/dds/participant.hpp"

namespace tvmpc::dds {

template <typename T>
class Topic {
  static_assert(std::is_trivially_copyable_v<T>,
                "tvmpc topic types must be fixed-size (no sequences or unbounded strings)");

 public:
  // `name` is the full DDS topic name, normally msg::TopicName(robot, MessageTraits<T>::kTopic).
  // Throws DdsError naming the topic on failure (e.g. same name already used with another type).
  Topic(const Participant& participant, std::string name)
      : name_(std::move(name)),
        entity_(Check(dds_create_topic(participant.handle(), msg::MessageTraits<T>::Descriptor(),
                                       name_.c_str(), nullptr, nullptr),
                      "create topic '" + name_ + "'")) {}

  dds_entity_t handle() const { return entity_.handle(); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Entity entity_;
};

}  // namespace tvmpc::dds

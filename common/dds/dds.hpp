#pragma once
// Convenience include for the whole typed DDS layer.

#include "common/dds/error.hpp"
#include "common/dds/messages.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"

#pragma once
// `groove-topic info`: what a recording holds, in the layout of `ros2 bag info`. Messages are
// counted by reading every chunk (which checks every CRC), not taken from the statistics record.

#include <string>

#include "groove/mcap/reader.hpp"

namespace groove::topic {

// The text to print; problems found are in reader.warnings() afterwards.
std::string describe_file(mcap::Reader& reader);

}  // namespace groove::topic

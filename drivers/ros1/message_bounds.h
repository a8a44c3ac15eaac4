#pragma once
/// The array lengths inside a serialised ROS 1 message, checked before it is
/// deserialised. roscpp's deserialiser resizes a variable-length array to the count it
/// reads before it reads the elements, so a damaged count makes it allocate gigabytes
/// (found by tests/fuzz/rosbag_fuzz.cpp: a tf2_msgs/TFMessage of 80 GB of transforms).
/// For the message types the bag import deserialises that carry such arrays
/// (tf2_msgs/TFMessage: transforms; sensor_msgs/Image: data; sensor_msgs/CameraInfo: D),
/// the count must fit the bytes left after it, each element taking at least its smallest
/// serialised size. Strings need no check: roscpp reads their bytes before it copies
/// them. Plain C++, no ROS.
#include <cstddef>
#include <cstdint>
#include <string>

namespace camstick::drivers {

/// Throws InputError "WHERE: ..." when an array of `datatype` (a ROS type name such as
/// "tf2_msgs/TFMessage") claims more elements than the `size` bytes of `data` can hold,
/// or when the message ends inside a field; other types are not inspected.
void check_message_array_lengths(const std::string& datatype, const std::uint8_t* data, std::size_t size,
                                 const std::string& where);

}  // namespace camstick::drivers

#pragma once
/// OpenCV's predefined ArUco dictionaries by name (DICT_4X4_50 ... DICT_APRILTAG_36h11),
/// without exposing OpenCV: the renderer draws markers from these bit patterns and the
/// detector looks the dictionary up by the same name.
#include <string>
#include <vector>

namespace camstick::vision {

/// Every name that dictionary_id accepts.
const std::vector<std::string>& dictionary_names();

/// OpenCV's cv::aruco::PREDEFINED_DICTIONARY_NAME value of `name`; throws InputError
/// "<context>: unknown ArUco dictionary 'NAME' (expected one of ...)" otherwise.
int dictionary_id(const std::string& name, const std::string& context);

/// Number of markers in the dictionary.
int dictionary_size(const std::string& name, const std::string& context);

/// The marker's inner bits (bits x bits, row-major from the top-left of the printed
/// marker, 1 = white), without the one-cell black border.
struct MarkerBits {
  int bits = 0;             ///< cells per side of the inner code
  std::vector<int> white;   ///< bits*bits values in {0, 1}
};
MarkerBits marker_bits(const std::string& dictionary, int id, const std::string& context);

}  // namespace camstick::vision

#include "core/vision/aruco_dictionary.h"

#include <fmt/format.h>

#include <opencv2/aruco.hpp>

#include "core/errors.h"

namespace camstick::vision {
namespace {

struct NamedDictionary {
  const char* name;
  cv::aruco::PREDEFINED_DICTIONARY_NAME id;
};

constexpr NamedDictionary kDictionaries[] = {
    {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
    {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
    {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
    {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
    {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
    {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
    {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
    {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
    {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
    {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
    {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
    {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
    {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
    {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
    {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
    {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
    {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
    {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
    {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
    {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
    {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
};

}  // namespace

const std::vector<std::string>& dictionary_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& d : kDictionaries) out.emplace_back(d.name);
    return out;
  }();
  return names;
}

int dictionary_id(const std::string& name, const std::string& context) {
  for (const auto& d : kDictionaries) {
    if (name == d.name) return static_cast<int>(d.id);
  }
  throw InputError(fmt::format("{}: unknown ArUco dictionary '{}' (expected one of {})", context, name,
                               fmt::join(dictionary_names(), ", ")));
}

int dictionary_size(const std::string& name, const std::string& context) {
  const auto dictionary = cv::aruco::getPredefinedDictionary(dictionary_id(name, context));
  return dictionary->bytesList.rows;
}

MarkerBits marker_bits(const std::string& name, int id, const std::string& context) {
  const auto dictionary = cv::aruco::getPredefinedDictionary(dictionary_id(name, context));
  if (id < 0 || id >= dictionary->bytesList.rows) {
    throw InputError(fmt::format("{}: marker id {} is not in {} (expected 0..{})", context, id, name,
                                 dictionary->bytesList.rows - 1));
  }
  const cv::Mat bits = cv::aruco::Dictionary::getBitsFromByteList(dictionary->bytesList.rowRange(id, id + 1),
                                                                  dictionary->markerSize);
  MarkerBits out;
  out.bits = dictionary->markerSize;
  out.white.resize(static_cast<size_t>(out.bits * out.bits));
  for (int r = 0; r < out.bits; ++r) {
    for (int c = 0; c < out.bits; ++c) out.white[static_cast<size_t>(r * out.bits + c)] = bits.at<uchar>(r, c) ? 1 : 0;
  }
  return out;
}

}  // namespace camstick::vision

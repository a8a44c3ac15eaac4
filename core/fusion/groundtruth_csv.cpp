#include "core/fusion/groundtruth_csv.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/errors.h"
#include "core/geometry/se3.h"
#include "core/io/text_input.h"

namespace camstick::fusion {

std::string format_groundtruth_csv(const std::vector<ImageStamp>& images,
                                   const std::vector<CameraEstimate>& estimates) {
  if (images.size() != estimates.size()) throw std::invalid_argument("format_groundtruth_csv: one estimate per image");
  std::string out = "timestamp_s,image,tx,ty,tz,qx,qy,qz,qw";
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) out += fmt::format(",c{}{}", r, c);
  }
  out += ",valid,status\n";
  for (size_t k = 0; k < images.size(); ++k) {
    const CameraEstimate& e = estimates[k];
    out += fmt::format("{:.9f},{}", images[k].t_s, images[k].file);
    if (e.valid) {
      const Eigen::Quaterniond q(e.T_W_C.linear());
      const Eigen::Vector3d t = e.T_W_C.translation();
      out += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", t.x(), t.y(), t.z(), q.x(), q.y(),
                         q.z(), q.w());
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) out += fmt::format(",{:.17g}", e.covariance(r, c));
      }
    } else {
      for (int n = 0; n < 7 + 36; ++n) out += ",nan";
    }
    out += fmt::format(",{},{}\n", e.valid ? 1 : 0, to_string(e.status));
  }
  return out;
}

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t comma = line.find(','); comma != std::string::npos; comma = line.find(',', start)) {
    fields.push_back(io::trim(std::string_view(line).substr(start, comma - start)));
    start = comma + 1;
  }
  fields.push_back(io::trim(std::string_view(line).substr(start)));
  return fields;
}

}  // namespace

std::vector<GroundTruthRow> parse_groundtruth_csv(const std::string& text, const std::string& source) {
  std::vector<GroundTruthRow> rows;
  std::map<std::string, size_t> column;
  std::vector<std::string> names = {"timestamp_s", "image", "tx", "ty",    "tz",    "qx",
                                    "qy",          "qz",    "qw", "valid", "status"};
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) names.push_back(fmt::format("c{}{}", r, c));
  }
  for (const io::TextLine& line : io::split_lines(text)) {
    const std::string trimmed = io::trim(line.text);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    const std::vector<std::string> fields = split_fields(trimmed);
    if (column.empty()) {
      for (size_t i = 0; i < fields.size(); ++i) column[fields[i]] = i;
      for (const std::string& name : names) {
        if (!column.count(name)) {
          throw InputError(
              fmt::format("{}:{}: no column '{}' (expected the header of camstick fuse: timestamp_s,image,"
                          "tx,ty,tz,qx,qy,qz,qw,c00..c55,valid,status)",
                          source, line.number, name));
        }
      }
      continue;
    }
    if (fields.size() < column.size()) {
      throw InputError(fmt::format("{}:{}: {} fields (expected {} as in the header)", source, line.number,
                                   fields.size(), column.size()));
    }
    const auto number = [&](const std::string& name) {
      const std::string& field = fields[column.at(name)];
      const auto value = io::parse_number(field);
      if (!value || !std::isfinite(*value)) {
        throw InputError(fmt::format("{}:{}: column {} is '{}' (expected a finite number in a valid row)", source,
                                     line.number, name, field));
      }
      return *value;
    };
    GroundTruthRow row;
    row.t_s = number("timestamp_s");
    row.image = fields[column.at("image")];
    row.status = fields[column.at("status")];
    const std::string& valid = fields[column.at("valid")];
    if (valid != "0" && valid != "1") {
      throw InputError(fmt::format("{}:{}: column valid is '{}' (expected 1 or 0)", source, line.number, valid));
    }
    row.valid = valid == "1";
    if (row.valid) {
      double v[7];  // in column order, so that the first bad column is the one named
      const char* pose_columns[7] = {"tx", "ty", "tz", "qx", "qy", "qz", "qw"};
      for (int i = 0; i < 7; ++i) v[i] = number(pose_columns[i]);
      const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      row.T_W_C = se3::from_tq(Eigen::Vector3d(v[0], v[1], v[2]), q.normalized());
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) row.covariance(r, c) = number(fmt::format("c{}{}", r, c));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace camstick::fusion

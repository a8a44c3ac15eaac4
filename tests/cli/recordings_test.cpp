// Recordings as real tools leave them, through `camstick import` as a user runs it:
// a libsurvive recorder killed mid-line, a .rec.gz whose gzip stream was cut (written with
// zlib as survive-cli writes it, then truncated), EXTERNAL_POSE-only objects, hex-float
// recordings, one object named twice; then `evaluate` on the import, which states no
// rate, without a calibration. Expected poses come from the test's own reading of the
// numbers it wrote (strtod) and its own zlib inflate of the cut file; the rigidity from
// Eigen directly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include <fmt/format.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "core/geometry/pose_ops.h"
#include "core/geometry/se3.h"
#include "core/io/atomic_file.h"
#include "core/io/dataset_io.h"
#include "tests/support/run_camstick.h"
#include "tests/support/temp_dir.h"

namespace camstick {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::CommandRun;

/// A recording line by line, as survive_recording.c prints it ("%0.6f " per number, or
/// "%0.6a " with USE_HEX_FLOAT_PRINTF), and the poses the printed numbers stand for.
struct Recording {
  std::vector<std::string> lines;
  /// Per line: the object and the pose its numbers give (read back with strtod), when the
  /// line is a pose line.
  struct Pose6 {
    std::string object;
    double t_s;
    Pose T;
  };
  std::vector<std::optional<Pose6>> poses;
  std::string text() const {
    std::string out;
    for (const std::string& l : lines) out += l;
    return out;
  }
  /// The poses of `object` in the first `count` lines.
  Trajectory of(const std::string& object, std::size_t count) const {
    Trajectory out;
    for (std::size_t i = 0; i < count && i < poses.size(); ++i) {
      if (poses[i] && poses[i]->object == object) out.push_back({poses[i]->t_s, poses[i]->T});
    }
    return out;
  }
};

std::string number(double x, bool hex) {
  char text[64];
  std::snprintf(text, sizeof(text), hex ? "%0.6a " : "%0.6f ", x);
  return text;
}

void add_pose(Recording& r, double t, const std::string& object, const Pose& T, const std::string& kind, bool hex) {
  Eigen::Quaterniond q(T.linear());
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::Vector3d& p = T.translation();
  std::string line = number(t, hex) + object + " " + kind + " ";
  std::vector<double> printed;
  for (const double x : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) {
    line += number(x, hex);
    printed.push_back(std::strtod(number(x, hex).c_str(), nullptr));
  }
  line += kind == "POSE" ? "\r\n" : "\n";  // POSE ends in CR LF, EXTERNAL_POSE in LF
  r.lines.push_back(line);
  const Eigen::Quaterniond qp(printed[3], printed[4], printed[5], printed[6]);
  r.poses.push_back(Recording::Pose6{object, std::strtod(number(t, hex).c_str(), nullptr),
                                     se3::from_tq(Eigen::Vector3d(printed[0], printed[1], printed[2]), qp)});
}

void add_other(Recording& r, const std::string& line) {
  r.lines.push_back(line);
  r.poses.push_back(std::nullopt);
}

/// Two wands on a rigid stick moving for `seconds` at 250 Hz (WM1 = WM0 * a 20 cm offset,
/// with 1 mm / 1 mrad of noise), the other line kinds of a recording between them.
Recording wands(double seconds, const std::array<std::string, 2>& names, const std::string& kind, bool hex) {
  Recording r;
  add_other(r, number(0.0, hex) + "INFO LOG survive-cli recording\r\n");
  add_other(r, number(0.0, hex) + "OPTION record s run.rec\n");
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const Pose offset =
      se3::from_tq(Eigen::Vector3d(0.2, 0.01, -0.02), Eigen::Quaterniond(0.99, 0.1, 0.05, 0.0).normalized());
  for (int i = 0; i < static_cast<int>(seconds * 250); ++i) {
    const double t = 1.25 + i * 0.004;
    Vector6d xi;
    xi << 0.5 * std::sin(0.7 * t), 0.3 * std::cos(0.5 * t), 1.0 + 0.05 * t, 0.3 * std::sin(0.4 * t), 0.2 * t, 0.1;
    const Pose H1 = se3::exp(xi);
    Vector6d n;
    for (int k = 0; k < 6; ++k) n[k] = noise(rng);
    const Pose H2 = H1 * offset * se3::exp(n);
    add_pose(r, t, names[0], H1, kind, hex);
    add_pose(r, t + 0.001, names[1], H2, kind, hex);
    add_other(r, number(t, hex) + names[0] + " VELOCITY " + number(0.1, hex) + number(0.0, hex) + number(0.0, hex) +
                     number(0.0, hex) + number(0.0, hex) + number(0.0, hex) + "\r\n");
    if (i % 50 == 0) add_other(r, number(t, hex) + "0 LH_POSE " + number(1.0, hex) + "\r\n");
  }
  return r;
}

CommandRun run(const std::vector<std::string>& arguments) { return testing::run_camstick(arguments); }

void expect_poses(const Trajectory& imported, const Trajectory& expected, const std::string& what) {
  ASSERT_EQ(imported.size(), expected.size()) << what;
  ASSERT_FALSE(expected.empty()) << what;
  for (size_t i = 0; i < expected.size(); ++i) {
    // The dataset's TUM files keep 17 significant digits: the printed numbers come back
    // to 1e-12 (normalising the quaternion once more moves it by ~1e-16).
    ASSERT_NEAR(imported[i].t_s, expected[i].t_s, 1e-9) << what << " " << i;
    const PoseError e = pose_error(expected[i].pose, imported[i].pose);
    ASSERT_LT(e.translation_m, 1e-12) << what << " " << i;
    ASSERT_LT(e.rotation_rad, 1e-12) << what << " " << i;
  }
}

void write_gzip(const std::filesystem::path& path, const std::string& text) {
  gzFile gz = gzopen(path.c_str(), "wb");  // survive-cli --record x.rec.gz: zlib's gzopen
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(gz), Z_OK);
}

/// What zlib's inflate gets out of `bytes` (a gzip stream, cut or not): the test's own
/// decompression, independent of the importer's gzread loop.
std::string inflate_all(const std::string& bytes) {
  z_stream s{};
  EXPECT_EQ(inflateInit2(&s, 16 + MAX_WBITS), Z_OK);
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  s.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buffer[1 << 14];
  int code = Z_OK;
  do {
    s.next_out = reinterpret_cast<Bytef*>(buffer);
    s.avail_out = sizeof(buffer);
    code = inflate(&s, Z_NO_FLUSH);
    out.append(buffer, sizeof(buffer) - s.avail_out);
  } while (code == Z_OK && (s.avail_in > 0 || s.avail_out == 0));
  inflateEnd(&s);
  return out;
}

long complete_lines(const std::string& text) { return static_cast<long>(std::count(text.begin(), text.end(), '\n')); }

// survive-cli killed while writing: the last line holds 5 of its 10 fields and no line end.
TEST(Recordings, AKilledRecordersCutLastLineIsReportedAndTheRestImports) {
  const testing::TempDir dir;
  const Recording r = wands(2.0, {"WM0", "WM1"}, "POSE", false);
  const std::string text = r.text();
  // Cut inside the last WM0 POSE line, after its fifth field.
  std::size_t last_pose = r.lines.size() - 1;
  while (!r.poses[last_pose] || r.poses[last_pose]->object != "WM0") --last_pose;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < last_pose; ++i) offset += r.lines[i].size();
  const std::string& line = r.lines[last_pose];
  std::size_t cut = 0;
  for (int spaces = 0; spaces < 5; ++cut) spaces += line[cut] == ' ';
  const auto rec = dir.path() / "killed.rec";
  io::write_file_atomically(rec, text.substr(0, offset + cut));
  const CommandRun c = run({"import", rec.string(), "--out", (dir.path() / "d").string()});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr(fmt::format("killed.rec: line {} ({} bytes) has no line end: cut when the recorder "
                                              "stopped, not imported",
                                              last_pose + 1, cut)));
  const Dataset d = io::load_dataset(dir.path() / "d");
  expect_poses(d.controller_1, r.of("WM0", last_pose), "WM0");
  expect_poses(d.controller_2, r.of("WM1", last_pose), "WM1");
  EXPECT_THAT(d.metadata.provenance.at("cut_line"), HasSubstr(fmt::format("line {}", last_pose + 1)));
}

// survive-cli writing FILE.rec.gz through zlib, killed: the file ends inside the deflate
// stream, or inside the 8-byte trailer (CRC32, length). Every line the stream holds
// imports, with a warning; a stream whose trailer is wrong is refused.
TEST(Recordings, ACutGzipStreamImportsItsCompleteLinesWithAWarning) {
  const testing::TempDir dir;
  const Recording r = wands(8.0, {"WM0", "WM1"}, "POSE", false);
  const auto whole = dir.path() / "whole.rec.gz";
  write_gzip(whole, r.text());
  const std::string bytes = io::read_file(whole);
  ASSERT_EQ(inflate_all(bytes), r.text());
  for (const std::size_t keep : {bytes.size() / 3, bytes.size() / 2 + 17, bytes.size() - 9, bytes.size() - 4,
                                 bytes.size() - 1}) {
    const auto cut = dir.path() / fmt::format("cut_{}.rec.gz", keep);
    io::write_file_atomically(cut, bytes.substr(0, keep));
    const std::string prefix = inflate_all(bytes.substr(0, keep));
    ASSERT_EQ(prefix, r.text().substr(0, prefix.size()));
    const long lines = complete_lines(prefix);
    const auto out = dir.path() / fmt::format("d_{}", keep);
    const CommandRun c = run({"import", cut.string(), "--out", out.string()});
    ASSERT_EQ(c.exit_code, 0) << keep << ": " << c.output;
    EXPECT_THAT(c.output, HasSubstr(fmt::format("cut_{}.rec.gz: the gzip stream ends early (zlib: unexpected end of "
                                                "file): imported the {} complete lines before the cut",
                                                keep, lines)))
        << keep;
    const Dataset d = io::load_dataset(out);
    expect_poses(d.controller_1, r.of("WM0", static_cast<std::size_t>(lines)), "WM0");
    expect_poses(d.controller_2, r.of("WM1", static_cast<std::size_t>(lines)), "WM1");
    EXPECT_THAT(d.metadata.provenance.at("stream_cut"), HasSubstr("ends early"));
  }
  // The whole file imports without a word about cuts.
  const CommandRun c = run({"import", whole.string(), "--out", (dir.path() / "whole").string()});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, Not(HasSubstr("warning")));
  // A trailer whose CRC is wrong: the stream is damaged, not cut.
  std::string damaged = bytes;
  damaged[damaged.size() - 8] = static_cast<char>(damaged[damaged.size() - 8] ^ 0x5a);
  io::write_file_atomically(dir.path() / "crc.rec.gz", damaged);
  const CommandRun bad = run({"import", (dir.path() / "crc.rec.gz").string(), "--out", (dir.path() / "x").string()});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("crc.rec.gz: the gzip stream is damaged (incorrect data check"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x"));
}

TEST(Recordings, OneObjectNamedTwiceIsOneClearError) {
  const testing::TempDir dir;
  const auto rec = dir.path() / "t20.rec";
  io::write_file_atomically(rec, wands(0.1, {"T20", "WM1"}, "POSE", false).text());
  const CommandRun c = run({"import", rec.string(), "--out", (dir.path() / "d").string(), "--objects", "T20,T20"});
  EXPECT_EQ(c.exit_code, 2) << c.output;
  EXPECT_THAT(c.output, HasSubstr("--objects T20,T20: T20 named twice (expected two different objects, one per "
                                  "controller, e.g. WM0,WM1)"));
  EXPECT_THAT(c.output, Not(HasSubstr("no POSE")));
}

// Poses given to libsurvive from outside are recorded as EXTERNAL_POSE (LF-terminated);
// objects that have only those import from them. An object with both gives its POSE lines.
TEST(Recordings, ObjectsWithOnlyExternalPoseLinesImport) {
  const testing::TempDir dir;
  Recording r = wands(1.0, {"replay_WM0", "replay_WM1"}, "EXTERNAL_POSE", false);
  const auto rec = dir.path() / "external.rec";
  io::write_file_atomically(rec, r.text());
  const CommandRun c = run({"import", rec.string(), "--out", (dir.path() / "d").string(), "--objects",
                            "replay_WM0,replay_WM1"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr("(replay_WM0 EXTERNAL_POSE)"));
  const Dataset d = io::load_dataset(dir.path() / "d");
  expect_poses(d.controller_1, r.of("replay_WM0", r.lines.size()), "replay_WM0");
  expect_poses(d.controller_2, r.of("replay_WM1", r.lines.size()), "replay_WM1");
  // The same objects with their own POSE lines too: those are used, the others counted.
  Recording both = wands(1.0, {"WM0", "WM1"}, "POSE", false);
  const Recording external = wands(1.0, {"WM0", "WM1"}, "EXTERNAL_POSE", false);
  both.lines.insert(both.lines.end(), external.lines.begin(), external.lines.end());
  io::write_file_atomically(rec, both.text());
  const CommandRun m = run({"import", rec.string(), "--out", (dir.path() / "m").string()});
  ASSERT_EQ(m.exit_code, 0) << m.output;
  EXPECT_THAT(m.output, HasSubstr("EXTERNAL_POSE of WM0 (its POSE lines used) 250"));
  expect_poses(io::load_dataset(dir.path() / "m").controller_1, both.of("WM0", both.poses.size()), "WM0");
}

// A libsurvive built with USE_HEX_FLOAT_PRINTF: every number "%0.6a". Read exactly (the
// test reads the same text with strtod), and the import says so.
TEST(Recordings, HexFloatRecordingsAreReadAndNamed) {
  const testing::TempDir dir;
  const Recording r = wands(1.0, {"WM0", "WM1"}, "POSE", true);
  ASSERT_THAT(r.lines[3], HasSubstr("0x1."));
  const auto rec = dir.path() / "hex.rec";
  io::write_file_atomically(rec, r.text());
  const CommandRun c = run({"import", rec.string(), "--out", (dir.path() / "d").string()});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr("hex.rec: numbers in hex-float form (libsurvive built with USE_HEX_FLOAT_PRINTF"));
  const Dataset d = io::load_dataset(dir.path() / "d");
  expect_poses(d.controller_1, r.of("WM0", r.lines.size()), "WM0");
  EXPECT_EQ(d.metadata.provenance.at("number_format"), "hex floats (libsurvive USE_HEX_FLOAT_PRINTF)");
}

// evaluate on an import: no rates.tracking_hz (the rate comes from the stamps) and no
// calibration (Table 2 needs none). Its rigidity is the distance of T_H1_H2 computed here
// with Eigen from the numbers the recording holds.
TEST(Recordings, EvaluateRunsOnALibsurviveImportWithoutRateOrCalibration) {
  const testing::TempDir dir;
  Recording r = wands(4.0, {"WM0", "WM1"}, "POSE", false);
  // Controller 2 at the stamps of controller 1, so that the pairs are exact (no interpolation).
  for (auto& p : r.poses) {
    if (p && p->object == "WM1") p->t_s -= 0.001;
  }
  Recording same;
  for (size_t i = 0; i < r.poses.size(); ++i) {
    if (r.poses[i]) add_pose(same, r.poses[i]->t_s, r.poses[i]->object, r.poses[i]->T, "POSE", false);
  }
  const auto rec = dir.path() / "run.rec";
  io::write_file_atomically(rec, same.text());
  ASSERT_EQ(run({"import", rec.string(), "--out", (dir.path() / "d").string()}).exit_code, 0);
  const CommandRun c = run({"evaluate", (dir.path() / "d").string(), "--no-figures"});
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output, HasSubstr("tracking rate 250.000 Hz (median interval of controller 1's 1000 stamps"));
  EXPECT_THAT(c.output, HasSubstr("left out: Table 4 (camera agreement): needs a hand-eye calibration (--calib)"));
  const nlohmann::json j = nlohmann::json::parse(io::read_file(dir.path() / "d/evaluation/evaluation.json"));
  const Trajectory h1 = same.of("WM0", same.lines.size()), h2 = same.of("WM1", same.lines.size());
  ASSERT_EQ(h1.size(), h2.size());
  double sum = 0.0;
  for (size_t i = 0; i < h1.size(); ++i) sum += (h1[i].pose.inverse() * h2[i].pose).translation().norm();
  EXPECT_EQ(j.at("rigidity").at("distance").at("count").get<long>(), static_cast<long>(h1.size()));
  EXPECT_NEAR(j.at("rigidity").at("distance").at("mean_mm").get<double>(), 1e3 * sum / h1.size(), 1e-9);
  EXPECT_NEAR(j.at("rigidity").at("max_gap_s").get<double>(), 1.5 * 0.004, 1e-9);
  EXPECT_FALSE(j.contains("camera_agreement"));
  EXPECT_EQ(j.at("left_out").at("Table 5 (optical against tracked)").get<std::string>(),
            "needs a hand-eye calibration (--calib)");
  // --rigidity-gap sets the gap.
  const CommandRun g = run({"evaluate", (dir.path() / "d").string(), "--no-figures", "--rigidity-gap", "0.5",
                            "--out", (dir.path() / "e").string()});
  ASSERT_EQ(g.exit_code, 0) << g.output;
  EXPECT_THAT(g.output, HasSubstr("rigidity gap 0.500000 s (given)"));
}

}  // namespace
}  // namespace camstick

#include "sim/fault_injection.h"

#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <random>

#include "sim/random_streams.h"

namespace camstick::sim {
namespace {

bool selected(const PoseSample& s, int device) { return device == 0 || s.device == device; }

/// One stream per (fault kind, device), created on first use, so that the draws for one
/// controller do not depend on the other's samples.
class FaultStreams {
 public:
  FaultStreams(std::uint64_t seed, const char* kind) : seed_(seed), kind_(kind) {}
  bool draw(int device, double probability) {
    auto it = streams_.find(device);
    if (it == streams_.end()) it = streams_.emplace(device, make_stream(seed_, kind_, device)).first;
    return uniform01(it->second) < probability;
  }

 private:
  std::uint64_t seed_;
  const char* kind_;
  std::map<int, std::mt19937_64> streams_;
};

}  // namespace

long inject_dropout(std::vector<PoseSample>& stream, int device, double t_begin_s, double t_end_s) {
  const auto before = stream.size();
  std::erase_if(stream, [&](const PoseSample& s) {
    return selected(s, device) && s.t_s >= t_begin_s && s.t_s < t_end_s;
  });
  return static_cast<long>(before - stream.size());
}

long inject_reordering(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed) {
  FaultStreams draws(seed, "fault.reorder");
  long swaps = 0;
  for (size_t i = 0; i + 1 < stream.size(); ++i) {
    if (!selected(stream[i], device) || !(stream[i].t_s < stream[i + 1].t_s)) continue;
    if (!draws.draw(stream[i].device, probability)) continue;
    std::swap(stream[i], stream[i + 1]);
    ++swaps;
    // The delayed sample now sits at i + 1; the next swap may start at i + 3 at the
    // earliest, so that no sample is delayed twice and each swap costs one sample.
    i += 2;
  }
  return swaps;
}

long inject_repeats(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed) {
  FaultStreams draws(seed, "fault.repeat");
  std::vector<PoseSample> out;
  out.reserve(stream.size());
  long repeats = 0;
  for (const PoseSample& s : stream) {
    out.push_back(s);
    if (selected(s, device) && draws.draw(s.device, probability)) {
      out.push_back(s);
      ++repeats;
    }
  }
  stream = std::move(out);
  return repeats;
}

long inject_nans(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed) {
  FaultStreams draws(seed, "fault.nan");
  long count = 0;
  for (PoseSample& s : stream) {
    if (!selected(s, device) || !draws.draw(s.device, probability)) continue;
    s.T_W_H.translation()[count % 3] = std::numeric_limits<double>::quiet_NaN();
    ++count;
  }
  return count;
}

long inject_non_unit_quaternions(std::vector<PoseSample>& stream, int device, double probability, double norm,
                                 std::uint64_t seed) {
  FaultStreams draws(seed, "fault.quaternion");
  long count = 0;
  for (PoseSample& s : stream) {
    if (!selected(s, device) || !draws.draw(s.device, probability)) continue;
    Eigen::Quaterniond q(s.T_W_H.linear());
    q.coeffs() *= norm;
    // Eigen's conversion assumes a unit quaternion; a scaled one gives a matrix that is
    // not a rotation, as in a driver that trusts its input.
    s.T_W_H.linear() = q.toRotationMatrix();
    ++count;
  }
  return count;
}

long inject_invalid_flags(std::vector<PoseSample>& stream, int device, double probability, std::uint64_t seed) {
  FaultStreams draws(seed, "fault.invalid");
  long count = 0;
  for (PoseSample& s : stream) {
    if (!selected(s, device) || !draws.draw(s.device, probability)) continue;
    s.valid = false;
    ++count;
  }
  return count;
}

long inject_jump(std::vector<PoseSample>& stream, int device, double t_begin_s, double t_end_s, const Pose& T_jump) {
  long count = 0;
  for (PoseSample& s : stream) {
    if (!selected(s, device) || s.t_s < t_begin_s || s.t_s >= t_end_s) continue;
    s.T_W_H = s.T_W_H * T_jump;
    ++count;
  }
  return count;
}

long inject_world_jump(std::vector<PoseSample>& stream, int device, double t_begin_s, double t_end_s,
                       const Pose& T_jump) {
  long count = 0;
  for (PoseSample& s : stream) {
    if (!selected(s, device) || s.t_s < t_begin_s || s.t_s >= t_end_s) continue;
    s.T_W_H = T_jump * s.T_W_H;
    ++count;
  }
  return count;
}

}  // namespace camstick::sim

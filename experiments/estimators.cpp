#include "experiments/estimators.h"

#include "core/fusion/filter_registry.h"

namespace camstick::experiments {

std::vector<std::string> baseline_filters() {
  std::vector<std::string> names;
  for (const fusion::FilterDescriptor& d : fusion::filter_descriptors()) {
    if (d.role == fusion::FilterRole::kBaseline) names.push_back(d.name);
  }
  return names;
}

std::vector<std::string> compared_filters() {
  std::vector<std::string> names;
  for (const fusion::FilterDescriptor& d : fusion::filter_descriptors()) {
    if (d.role != fusion::FilterRole::kBaseline) names.push_back(d.name);
  }
  return names;
}

std::vector<std::string> vive_real_estimators() {
  std::vector<std::string> names, smoothed;
  for (const fusion::FilterDescriptor& d : fusion::filter_descriptors()) {
    if (d.role == fusion::FilterRole::kReconstruction) continue;
    names.push_back(d.name);
    if (d.smoother) smoothed.push_back(fusion::smoother_name(d.name));
  }
  names.insert(names.end(), smoothed.begin(), smoothed.end());
  return names;
}

}  // namespace camstick::experiments

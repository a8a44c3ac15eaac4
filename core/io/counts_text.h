#pragma once
/// A reason -> count map as text, the one way camstick's summaries, errors and reports
/// write one: "small_rotation 3; no_target 0" in the map's order, every entry (a zero says
/// the check ran and refused nothing); `none` for an empty map.
#include <map>
#include <string>

namespace camstick::io {

std::string counts_text(const std::map<std::string, long>& counts, const std::string& none = "none");

}  // namespace camstick::io

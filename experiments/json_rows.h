#pragma once
/// The one way a report turns a result struct into a JSON row: the struct's fields are
/// named once, and each goes into the row under its own name, which is therefore its JSON
/// key (snake case with its unit as suffix, as the report's JSON uses them):
///   CAMSTICK_JSON_ROW(HandEyeE3Row, id, stamps, cams_mean_mm, ...)
/// defines to_json(nlohmann::json&, const HandEyeE3Row&), so `nlohmann::json row = r;`
/// and arrays of rows convert. A std::optional field without a value is left out of the
/// row. (Keys sort in the JSON: the order of the list does not matter.)
#include <nlohmann/json.hpp>

#include <optional>

namespace camstick::experiments::json_rows {

template <class T>
void put(nlohmann::json& row, const char* key, const T& value) {
  row[key] = value;
}

template <class T>
void put(nlohmann::json& row, const char* key, const std::optional<T>& value) {
  if (value) row[key] = *value;
}

}  // namespace camstick::experiments::json_rows

#define CAMSTICK_JSON_ROW_FIELD(field) ::camstick::experiments::json_rows::put(json_row, #field, row.field);

/// Defines to_json for `Type` over its listed fields (in Type's namespace).
#define CAMSTICK_JSON_ROW(Type, ...)                                                \
  inline void to_json(nlohmann::json& json_row, const Type& row) {                  \
    NLOHMANN_JSON_EXPAND(NLOHMANN_JSON_PASTE(CAMSTICK_JSON_ROW_FIELD, __VA_ARGS__)) \
  }

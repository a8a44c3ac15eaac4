#pragma once
/// The one reader and writer of the dataset directory (core/io/dataset.h,
/// docs/dataset_format.md). Every producer (simulator, importers, drivers) writes through
/// write_dataset and every command reads through load_dataset, so the format has one
/// definition. dataset.yaml and its embedded scenario are parsed once, strictly, with
/// FILE:LINE errors.
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/dataset.h"

namespace camstick::io {

/// Loads a dataset directory (InputError naming the missing or malformed file). Required:
/// dataset.yaml and both tracking files; vision/, images/ and each part of truth/ are
/// optional (absent parts are empty).
Dataset load_dataset(const std::filesystem::path& directory);

/// Writes the dataset directory, every file atomically: tracking/, vision/ (when there is
/// a target observation), images/images.csv (when there are images), truth/ (when set),
/// and dataset.yaml last. `origin` is appended to each TUM header comment (producer,
/// version, seed). Files already in the directory that the dataset does not name are left
/// alone (images/*.png of an import, for instance).
void write_dataset(const Dataset& dataset, const std::filesystem::path& directory, const std::string& origin);

/// dataset.yaml text of the metadata, and back (`source_name` names the file in errors).
std::string format_metadata(const DatasetMetadata& metadata);
DatasetMetadata parse_metadata(const std::string& text, const std::string& source_name);

/// Parses images.csv text: a header `timestamp_s,file` (s), `timestamp,file` (s) or
/// EuRoC's `#timestamp [ns],filename` (integer ns), then one image a line with strictly
/// increasing stamps.
std::vector<ImageStamp> parse_images_csv(const std::string& text, const std::string& source_name);
/// images.csv in camstick's own header `timestamp_s,file`, stamps to the ns.
std::string format_images_csv(const std::vector<ImageStamp>& images);
/// Its header line, and one image's line (for a writer that streams: stream_file_writer.h).
std::string format_images_csv_header();
void append_images_csv_line(std::string& out, const ImageStamp& image);

/// Writes DIR/dataset.yaml atomically after checking that it loads back (as write_dataset
/// does last): for a producer that streams the other files itself (an import).
void write_dataset_yaml(const DatasetMetadata& metadata, const std::filesystem::path& directory);

}  // namespace camstick::io

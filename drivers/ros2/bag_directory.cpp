#include "drivers/ros2/bag_directory.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "drivers/ros2/mcap_reader.h"
#include "drivers/ros2/sqlite_bag_reader.h"
#include "drivers/ros2/sqlite_bag_writer.h"

namespace camstick::ros2 {

namespace fs = std::filesystem;

namespace {

/// "bag_12.db3" -> ("bag", 12): files of a split bag sort by their number, not as text.
std::pair<std::string, long> split_key(const fs::path& file) {
  const std::string stem = file.stem().string();
  const std::size_t underscore = stem.rfind('_');
  if (underscore != std::string::npos && underscore + 1 < stem.size() &&
      std::all_of(stem.begin() + static_cast<long>(underscore) + 1, stem.end(), ::isdigit) &&
      stem.size() - underscore - 1 < 10) {
    return {stem.substr(0, underscore), std::stol(stem.substr(underscore + 1))};
  }
  return {stem, -1};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

BagDirectoryReader::BagDirectoryReader(const fs::path& directory) : directory_(directory) {
  if (!fs::is_directory(directory)) throw InputError(directory.string() + ": not a directory");
  const fs::path yaml = directory / "metadata.yaml";
  if (fs::exists(yaml)) {
    metadata_ = parse_bag_metadata(read_text(yaml), yaml.string());
    for (const std::string& w : metadata_->warnings) report_.warnings.push_back(w);
    const BagMetadata& md = *metadata_;
    if (!md.compression_format.empty() || !md.compression_mode.empty()) {
      throw InputError(yaml.string() + ": compression_format '" + md.compression_format + "', compression_mode '" +
                       md.compression_mode +
                       "' (camstick reads uncompressed rosbag2 storage; `ros2 bag convert` writes one; MCAP's "
                       "own chunk compression is read)");
    }
    if (md.storage_identifier != "sqlite3" && md.storage_identifier != "mcap") {
      throw InputError(yaml.string() + ": storage_identifier '" + md.storage_identifier +
                       "' (expected sqlite3 or mcap)");
    }
    for (const std::string& relative : md.relative_file_paths) {
      const fs::path listed(relative);
      if (listed.is_absolute() || std::find(listed.begin(), listed.end(), "..") != listed.end()) {
        throw InputError(yaml.string() + ": relative_file_paths entry '" + relative +
                         "' (expected a file inside the bag directory)");
      }
      // Older rosbag2 listed "DIR/file"; newer ones "file".
      fs::path file = directory / listed;
      if (!fs::exists(file) && fs::exists(directory / listed.filename())) file = directory / listed.filename();
      if (!fs::is_regular_file(file)) {
        throw InputError(yaml.string() + ": lists '" + relative + "', which is not in " + directory.string());
      }
      files_.push_back(file);
    }
  } else {
    std::vector<fs::path> found;
    bool sqlite = false, mcap = false;
    for (const fs::directory_entry& e : fs::directory_iterator(directory)) {
      if (!e.is_regular_file()) continue;
      const std::string ext = e.path().extension().string();
      if (ext == ".db3") sqlite = true;
      if (ext == ".mcap") mcap = true;
      if (ext == ".db3" || ext == ".mcap") found.push_back(e.path());
    }
    if (found.empty()) {
      throw InputError(directory.string() +
                       ": no metadata.yaml and no .db3 or .mcap file (expected a rosbag2 "
                       "directory)");
    }
    if (sqlite && mcap) {
      throw InputError(directory.string() +
                       ": no metadata.yaml and both .db3 and .mcap files (expected one "
                       "storage)");
    }
    std::sort(found.begin(), found.end(),
              [](const fs::path& a, const fs::path& b) { return split_key(a) < split_key(b); });
    files_ = found;
    std::string names;
    for (const fs::path& f : files_) names += (names.empty() ? "" : ", ") + f.filename().string();
    report_.warnings.push_back(directory.string() +
                               ": no metadata.yaml (the recorder did not finish?): reading the files it has: " + names);
  }
  for (const fs::path& f : files_) {
    std::error_code error;
    const std::uintmax_t size = fs::file_size(f, error);
    sizes_.push_back(error ? 0 : size);
  }
}

double BagDirectoryReader::fraction_read() const {
  double total = 0, done = 0;
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const double size = static_cast<double>(sizes_[i]);
    total += size;
    const bool finished = i + 1 < next_file_ || (i + 1 == next_file_ && !current_);
    if (finished) done += size;
    if (i + 1 == next_file_ && current_) done += size * std::max(0.0, current_->fraction_read());
  }
  return total > 0 ? done / total : 1.0;
}

std::unique_ptr<MessageStream> BagDirectoryReader::open_file(const fs::path& file) const {
  if (file.extension() == ".mcap") return std::make_unique<McapReader>(file);
  if (file.extension() == ".db3") return std::make_unique<SqliteBagReader>(file);
  throw InputError(file.string() + ": neither .db3 nor .mcap (expected rosbag2's sqlite3 or mcap storage)");
}

void BagDirectoryReader::finish_current() {
  const StreamReport& r = current_->report();
  report_.bytes_lost += r.bytes_lost;
  report_.out_of_order += r.out_of_order;
  report_.warnings.insert(report_.warnings.end(), r.warnings.begin(), r.warnings.end());
  for (TopicInfo& t : current_->topics()) {
    const bool known = std::any_of(seen_topics_.begin(), seen_topics_.end(),
                                   [&](const TopicInfo& s) { return s.name == t.name && s.type_name == t.type_name; });
    if (!known) seen_topics_.push_back(std::move(t));
  }
  current_.reset();
}

const BagMessage* BagDirectoryReader::next() {
  while (true) {
    if (!current_) {
      if (next_file_ == files_.size()) return nullptr;
      current_ = open_file(files_[next_file_++]);
    }
    if (const BagMessage* m = current_->next()) {
      ++report_.messages;
      return m;
    }
    finish_current();
  }
}

std::vector<TopicInfo> BagDirectoryReader::topics() const {
  std::vector<TopicInfo> out = seen_topics_;
  const auto add = [&](const TopicInfo& t) {
    const bool known = std::any_of(out.begin(), out.end(),
                                   [&](const TopicInfo& s) { return s.name == t.name && s.type_name == t.type_name; });
    if (!known) out.push_back(t);
  };
  if (current_) {
    for (const TopicInfo& t : current_->topics()) add(t);
  }
  if (metadata_) {
    for (const BagTopicInformation& t : metadata_->topics) add(t.topic);
  }
  return out;
}

BagDirectoryWriter::BagDirectoryWriter(const fs::path& directory, BagStorage storage, McapWriterOptions mcap,
                                       std::string bag_name)
    : directory_(directory), storage_(storage) {
  if (fs::exists(directory) && !(fs::is_directory(directory) && fs::is_empty(directory))) {
    throw InputError(directory.string() +
                     ": exists and is not an empty directory (a rosbag2 directory is "
                     "written into a new one)");
  }
  fs::create_directories(directory);
  std::string name = std::move(bag_name);
  if (name.empty()) name = directory.filename().string();
  if (name.empty()) name = directory.parent_path().filename().string();
  const std::string file = name + "_0" + (storage == BagStorage::kSqlite3 ? ".db3" : ".mcap");
  metadata_.storage_identifier = storage == BagStorage::kSqlite3 ? "sqlite3" : "mcap";
  metadata_.relative_file_paths = {file};
  if (storage == BagStorage::kSqlite3) {
    file_ = std::make_unique<SqliteBagWriter>(directory / file);
  } else {
    file_ = std::make_unique<McapWriter>(directory / file, std::move(mcap));
  }
}

BagDirectoryWriter::~BagDirectoryWriter() = default;

void BagDirectoryWriter::add_topic(const TopicSpec& topic) {
  file_->add_topic(topic);
  BagTopicInformation t;
  t.topic.name = topic.name;
  t.topic.type_name = topic.type_name;
  t.topic.serialization_format = "cdr";
  t.topic.offered_qos_profiles = offered_qos_profiles_text(topic.qos);
  metadata_.topics.push_back(std::move(t));
}

void BagDirectoryWriter::write(std::string_view topic, std::int64_t log_time_ns, std::span<const std::uint8_t> cdr) {
  file_->write(topic, log_time_ns, cdr);
  for (BagTopicInformation& t : metadata_.topics) {
    if (t.topic.name == topic) ++t.message_count;
  }
  first_ns_ = metadata_.message_count == 0 ? log_time_ns : std::min(first_ns_, log_time_ns);
  last_ns_ = metadata_.message_count == 0 ? log_time_ns : std::max(last_ns_, log_time_ns);
  ++metadata_.message_count;
}

void BagDirectoryWriter::close() {
  if (closed_) return;
  metadata_.starting_time_ns = first_ns_;
  metadata_.duration_ns = last_ns_ - first_ns_;
  metadata_.files = {BagFileInformation{metadata_.relative_file_paths.front(), metadata_.starting_time_ns,
                                        metadata_.duration_ns, metadata_.message_count}};
  if (auto* sqlite = dynamic_cast<SqliteBagWriter*>(file_.get())) sqlite->set_metadata(metadata_);
  file_->close();
  const fs::path yaml = directory_ / "metadata.yaml";
  std::ofstream out(yaml, std::ios::binary);
  out << bag_metadata_yaml(metadata_);
  out.close();
  if (!out) throw std::runtime_error(yaml.string() + ": write failed");
  closed_ = true;
}

}  // namespace camstick::ros2

#include "core/io/stream_file_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "core/io/dataset_io.h"
#include "core/io/imu_csv.h"
#include "core/io/tum.h"

namespace camstick::io {

LineFileWriter::LineFileWriter(std::filesystem::path path, const std::string& head) : path_(std::move(path)) {
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  file_ = std::fopen(path_.string().c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path_.string() + ": cannot create (" + std::strerror(errno) + ")");
  buffer_.reserve(kBufferBytes + 4096);
  buffer_ = head;
}

LineFileWriter::~LineFileWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void LineFileWriter::line_added() {
  ++lines_;
  if (buffer_.size() >= kBufferBytes) flush();
}

void LineFileWriter::flush() {
  if (file_ == nullptr) throw std::logic_error(path_.string() + ": written after close()");
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    throw std::runtime_error(path_.string() + ": write failed (" + std::strerror(errno) + ")");
  }
  buffer_.clear();
}

void LineFileWriter::close() {
  if (file_ == nullptr) return;
  flush();
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  const int error = errno;
  std::fclose(file_);
  file_ = nullptr;
  if (failed) throw std::runtime_error(path_.string() + ": write failed (" + std::strerror(error) + ")");
}

namespace {

/// The stream files need strictly increasing stamps (their readers refuse anything else).
void require_after(const LineFileWriter& file, double t_s, double& last_t_s) {
  if (file.lines() > 0 && !(t_s > last_t_s)) {
    throw std::logic_error(file.path().string() + ": t_s " + std::to_string(t_s) + " not after " +
                           std::to_string(last_t_s));
  }
  last_t_s = t_s;
}

}  // namespace

void TumStreamWriter::add(const StampedPose& sample) {
  require_after(file_, sample.t_s, last_t_s_);
  append_tum_line(file_.buffer(), sample);
  file_.line_added();
}

ImuCsvStreamWriter::ImuCsvStreamWriter(const std::filesystem::path& path, const std::string& origin)
    : file_(path, format_imu_csv_header(origin)) {}

void ImuCsvStreamWriter::add(const ImuSample& sample) {
  require_after(file_, sample.t_s, last_t_s_);
  append_imu_csv_line(file_.buffer(), sample);
  file_.line_added();
}

ImagesCsvStreamWriter::ImagesCsvStreamWriter(const std::filesystem::path& path)
    : file_(path, format_images_csv_header()) {}

void ImagesCsvStreamWriter::add(const ImageStamp& image) {
  require_after(file_, image.t_s, last_t_s_);
  append_images_csv_line(file_.buffer(), image);
  file_.line_added();
}

}  // namespace camstick::io

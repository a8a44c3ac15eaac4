// camstick import SOURCE --out DATASET [--objects WM0,WM1] [--camera INTRINSICS]: a
// recording made elsewhere as a dataset directory (through core/io/dataset_io), so that
// detect, calibrate and fuse run on it unchanged. The source decides the reader:
//   *.rec, *.rec.gz   libsurvive recording (drivers/formats/libsurvive_recording.h)
//   DIR with mav0/    EuRoC layout written by `camstick export --euroc`
#include <fmt/format.h>

#include "cli/command.h"
#include "core/errors.h"
#include "core/io/dataset_io.h"
#include "core/version.h"
#include "drivers/formats/camera_intrinsics.h"
#include "drivers/formats/euroc.h"
#include "drivers/formats/libsurvive_recording.h"

namespace camstick::cli {
namespace {

struct ImportArgs {
  std::string source;
  std::string out;
  std::vector<std::string> objects = {"WM0", "WM1"};
  std::string camera;
  std::string camera_name = "cam0";
  double max_incidence_deg = 90.0;
};

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

Dataset import_libsurvive(const ImportArgs& args) {
  if (args.objects.size() != 2) {
    throw InputError(fmt::format("--objects {}: {} names (expected two, e.g. WM0,WM1)", fmt::join(args.objects, ","),
                                 args.objects.size()));
  }
  const drivers::LibsurviveImport recording =
      drivers::read_libsurvive_recording(args.source, {args.objects[0], args.objects[1]});
  Dataset d;
  d.metadata.source = "libsurvive";
  d.controller_1 = recording.controllers[0];
  d.controller_2 = recording.controllers[1];
  long skipped = 0;
  std::string kinds;
  for (const auto& [kind, count] : recording.skipped) {
    skipped += count;
    kinds += fmt::format(" {}={}", kind, count);
  }
  d.metadata.provenance = {{"recording", args.source},
                           {"objects", fmt::format("controller_1={}, controller_2={}", args.objects[0], args.objects[1])},
                           {"lines", std::to_string(recording.lines)},
                           {"lines_skipped", kinds.empty() ? "none" : kinds.substr(1)}};
  fmt::print("{}: {} lines; POSE lines imported: {} ({}) + {} ({}); skipped {}:{}\n", args.source, recording.lines,
             d.controller_1.size(), args.objects[0], d.controller_2.size(), args.objects[1], skipped,
             kinds.empty() ? " none" : kinds);
  return d;
}

void run_import(const ImportArgs& args) {
  Dataset d;
  if (ends_with(args.source, ".rec") || ends_with(args.source, ".rec.gz")) {
    d = import_libsurvive(args);
  } else if (std::filesystem::is_directory(std::filesystem::path(args.source) / "mav0")) {
    d = drivers::import_euroc(args.source);
    fmt::print("{}: EuRoC, {} + {} controller poses, {} images, {} ground-truth poses\n", args.source,
               d.controller_1.size(), d.controller_2.size(), d.images.size(),
               d.truth ? d.truth->camera_at_images.size() : 0);
  } else {
    throw InputError(args.source + ": unknown recording (expected a libsurvive .rec or .rec.gz, or an EuRoC "
                                   "directory with mav0/)");
  }
  if (!args.camera.empty()) {
    const drivers::IntrinsicsRead intrinsics =
        drivers::read_intrinsics(args.camera, args.camera_name, args.max_incidence_deg);
    d.metadata.camera = intrinsics.camera;
    d.metadata.provenance["camera"] = fmt::format("{} ({})", args.camera, intrinsics.format);
    fmt::print("camera: {} ({}): {} x {} px, f {:.3f} / {:.3f} px\n", args.camera, intrinsics.format,
               intrinsics.camera.width_px, intrinsics.camera.height_px, intrinsics.camera.fx_px,
               intrinsics.camera.fy_px);
  }
  d.metadata.camstick_version = version();
  d.metadata.commit = git_commit();
  io::write_dataset(d, args.out, fmt::format("camstick {} ({}) import {}", version(), git_commit(), args.source));
  fmt::print("dataset -> {}\n", args.out);
}

void setup_import(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* sub = app.add_subcommand("import", "Import a recording (libsurvive .rec/.rec.gz, EuRoC directory) as a "
                                               "dataset directory");
  sub->add_option("source", args->source, "Recording: FILE.rec, FILE.rec.gz or an EuRoC directory")->required();
  sub->add_option("--out", args->out, "Dataset directory to write")->required();
  sub->add_option("--objects", args->objects, "libsurvive objects of controller 1 and 2 (default WM0,WM1)")
      ->delimiter(',');
  sub->add_option("--camera", args->camera,
                  "Camera intrinsics: camstick camera YAML, Kalibr camchain or OpenCV FileStorage fisheye YAML");
  sub->add_option("--camera-name", args->camera_name, "Camera of a Kalibr camchain (default cam0)");
  sub->add_option("--max-incidence-deg", args->max_incidence_deg,
                  "Largest incidence angle the lens sees (deg), which Kalibr and OpenCV do not store (default 90)")
      ->check(CLI::Range(1.0, 179.0));
  sub->callback([args] { run_import(*args); });
}

}  // namespace

CAMSTICK_REGISTER_COMMAND("import", setup_import);

}  // namespace camstick::cli

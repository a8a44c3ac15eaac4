#pragma once
/// The EuRoC MAV dataset layout (ASL format) for a camstick dataset:
///   mav0/cam0/data.csv                        #timestamp [ns],filename
///   mav0/cam0/data/*.png                      the images, when the dataset has them
///   mav0/cam0/sensor.yaml                     T_BS = identity: the body frame of the
///                                             export is the camera frame
///   mav0/state_groundtruth_estimate0/data.csv ground truth T_W_C at the image stamps:
///     #timestamp [ns], p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [],
///     q_RS_y [], q_RS_z [], v_RS_R_x [m s^-1], ... , b_a_RS_S_z [m s^-2]  (EuRoC's 17
///     columns; camstick has no velocity or IMU bias there and writes 0)
///   mav0/controller_1/data.csv, controller_2/data.csv   measured T_W_H1, T_W_H2 in the
///     pose-sensor layout of EuRoC's vicon0/leica0 (#timestamp [ns], p x y z [m], q w x y z)
/// Stamps are integer ns: time_origin_ns + round(t_s * 1e9). Values are printed with 17
/// significant digits, so a dataset -> EuRoC -> dataset round trip is exact.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/io/dataset.h"

namespace camstick::drivers {

struct EurocExport {
  long images = 0, ground_truth = 0, images_copied = 0;
};

/// Writes the EuRoC directory (each file atomically); `ground_truth` is T_W_C at (some of)
/// the image stamps.
EurocExport export_euroc(const Dataset& dataset, const Trajectory& ground_truth, const std::filesystem::path& dir);

/// Reads an EuRoC directory written by export_euroc (or any with cam0 and two pose
/// sensors named controller_1 and controller_2) as a dataset: tracking from the
/// controllers (InputError when a file holds no pose), images from cam0. The ground
/// truth, state_groundtruth_estimate0, is EuRoC's body frame S (the IMU) in the world,
/// T_W_S: with mav0/cam0/sensor.yaml's T_BS (the camera's pose in the body frame) it is
/// converted to the camera truth T_W_C = T_W_S T_BS at the image stamps
/// (truth/camera_at_images.tum: the rows at image stamps, else T_W_S interpolated between
/// rows at most two median intervals apart, times T_BS); without it, it is kept as it is,
/// truth/body_groundtruth.tum, and the dataset has no camera truth. provenance
/// ground_truth says which. Stamps above 1e15 ns (absolute times) are kept relative to
/// the first whole second, which becomes time_origin_ns.
Dataset import_euroc(const std::filesystem::path& dir);

/// Ground truth T_W_C at the image stamps for export: the valid rows of
/// fused/groundtruth_per_image.csv when present, else the camera truth at the images (a
/// simulated dataset's, or one an import brought). `source` says which was used.
/// InputError when there is neither.
Trajectory ground_truth_at_images(const Dataset& dataset, std::string& source);

}  // namespace camstick::drivers

#pragma once
/// Sub-pixel marker corners from the marker's four border edges, exact for the fisheye
/// model. A straight 3D edge is seen along rays that lie in one plane through the
/// camera centre, whatever the lens distortion: edge points are found along the edge's
/// normal in the distorted image (area-conservation estimator on linear intensities:
/// unbiased for an antialiased step, unlike the gradient condition of cornerSubPix at an
/// L-shaped corner, which is biased by a few tenths of a pixel), unprojected to unit rays,
/// and a plane is fitted per edge; each corner is the ray where neighbouring planes meet,
/// projected back to pixels. Two passes: along the chord between the detector's
/// corners, then along the curve the first fit predicts.
#include <string>
#include <vector>

#include "core/camera/fisheye_camera.h"
#include "core/vision/gray_image.h"
#include "core/vision/marker_detector.h"

namespace camstick::vision {

struct EdgeRefinementOptions {
  bool enabled = true;
  bool srgb_input = false;       ///< pixel values are sRGB-encoded (linearised first); else linear
  int samples_per_edge = 24;     ///< edge points per border edge
  double max_half_window_px = 4.0;  ///< half-length of the intensity profile across the edge (px)
  double min_contrast = 0.02;    ///< white minus black level, fraction of full scale, for an edge point
  /// Throws InputError "<context>: edges.<field> ..." for a value out of range.
  void validate(const std::string& context) const;
};

/// The observations with each marker's corners replaced by the edge-plane intersections;
/// a marker whose edges cannot be fitted keeps the detector's corners.
/// `cells` is the number of cells across a marker including its black border (bits + 2).
std::vector<MarkerObservation> refine_corners_on_edges(const GrayImage& image,
                                                       const std::vector<MarkerObservation>& observations,
                                                       const FisheyeCamera& camera, int cells,
                                                       const EdgeRefinementOptions& options);

}  // namespace camstick::vision

#include "keypoint_selection.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace evermap::vision::internal {

namespace {

// Strongest first; ties broken by position so the order never depends on
// the detector's output order.
bool Stronger(const Candidate& a, const Candidate& b) {
  if (a.response != b.response) return a.response > b.response;
  if (a.pixel.v != b.pixel.v) return a.pixel.v < b.pixel.v;
  if (a.pixel.u != b.pixel.u) return a.pixel.u < b.pixel.u;
  return a.octave < b.octave;
}

}  // namespace

void RemoveSeamDuplicates(const EquirectCamera& camera, double radius_px,
                          std::vector<Candidate>& candidates) {
  const double w = camera.width();
  std::vector<size_t> left, right;  // indices within radius of the left/right image edge
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double u = candidates[i].pixel.u;
    if (u < -0.5 + radius_px) left.push_back(i);
    if (u >= w - 0.5 - radius_px) right.push_back(i);
  }
  std::vector<bool> drop(candidates.size(), false);
  for (size_t l : left) {
    for (size_t r : right) {
      if (l == r || drop[l] || drop[r]) continue;
      const Candidate& a = candidates[l];
      const Candidate& b = candidates[r];
      if (a.octave != b.octave) continue;
      const double du = a.pixel.u + w - b.pixel.u;  // wrapped column distance
      const double dv = a.pixel.v - b.pixel.v;
      if (du * du + dv * dv < radius_px * radius_px) drop[Stronger(a, b) ? r : l] = true;
    }
  }
  size_t out = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (!drop[i]) candidates[out++] = candidates[i];
  }
  candidates.resize(out);
}

void ApplyElevationMask(const EquirectCamera& camera, const FeatureOptions& options,
                        std::vector<Candidate>& candidates) {
  std::erase_if(candidates, [&](const Candidate& c) {
    const double theta = camera.Elevation(c.pixel.v);
    return theta < options.elevation_min_rad || theta > options.elevation_max_rad;
  });
}

void SelectBucketed(const EquirectCamera& camera, const FeatureOptions& options,
                    std::vector<Candidate>& candidates) {
  std::sort(candidates.begin(), candidates.end(), Stronger);
  const size_t budget = static_cast<size_t>(options.max_features);
  if (candidates.size() <= budget) return;

  const int cols = options.bucket_cols;
  const int rows = options.bucket_rows;
  const size_t per_bucket = (budget + static_cast<size_t>(cols * rows) - 1) /
                            static_cast<size_t>(cols * rows);
  std::vector<size_t> bucket_count(static_cast<size_t>(cols * rows), 0);
  std::vector<bool> taken(candidates.size(), false);
  size_t kept = 0;
  for (size_t i = 0; i < candidates.size() && kept < budget; ++i) {
    const Pixel& p = candidates[i].pixel;
    const int bc = std::clamp(static_cast<int>((p.u + 0.5) * cols / camera.width()), 0, cols - 1);
    const int br = std::clamp(static_cast<int>((p.v + 0.5) * rows / camera.height()), 0, rows - 1);
    size_t& count = bucket_count[static_cast<size_t>(br * cols + bc)];
    if (count < per_bucket) {
      ++count;
      taken[i] = true;
      ++kept;
    }
  }
  // Leftover budget (sparse buckets) goes to the strongest remaining ones.
  for (size_t i = 0; i < candidates.size() && kept < budget; ++i) {
    if (!taken[i]) {
      taken[i] = true;
      ++kept;
    }
  }
  size_t out = 0;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (taken[i]) candidates[out++] = candidates[i];
  }
  candidates.resize(out);
}

}  // namespace evermap::vision::internal

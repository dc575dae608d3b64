// The predicted place map as an OctoMap .bt (see temporal_export.h).
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/export/temporal_export.h"

namespace evermap::exporting {

std::vector<uint8_t> EncodeOctomapBt(const temporal::PlaceMap& place, std::span<const float> p) {
  if (p.size() != place.cell_count()) throw UsageError("EncodeOctomapBt: prediction size mismatch");
  octomap::OcTree tree(place.resolution_m());
  place.ForEachCell([&](const temporal::CellView& cell) {
    if (cell.index >= p.size()) return;
    const double q = std::clamp(static_cast<double>(p[cell.index]), 0.001, 0.999);
    tree.setNodeValue(octomap::OcTreeKey(cell.key.x, cell.key.y, cell.key.z), static_cast<float>(std::log(q / (1 - q))));
  });
  std::ostringstream out(std::ios::binary);
  if (!tree.writeBinary(out)) throw IoError("octomap: writing the binary tree failed");
  const std::string s = out.str();
  return {s.begin(), s.end()};
}

temporal::CellCounts WriteOctomapBt(const temporal::PlaceMap& place, std::span<const float> p,
                                    const std::string& path) {
  WriteFileAtomically(path, EncodeOctomapBt(place, p));
  return temporal::CountCells(p);
}

}  // namespace evermap::exporting

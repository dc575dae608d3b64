// Confusion matrices as PNG for experiment reports (the Table I report):
// panels side by side, each a grid with one row per true place and one
// column per chosen place plus a last "none" column (nothing could be
// scored). A cell shows its count; its shade runs from white (0) to dark
// blue (the row's total: every trial of that place) on the diagonal and to
// dark red off it, so mistakes stand out. Row labels ("1 kitchen") on the
// left of the first panel, column labels (the places' numbers, "none") on
// top; the panel's title above, its error rate below. Same input, same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace evermap::exporting {

struct ConfusionPanel {
  std::string title;
  // counts[truth][chosen], labels.size() rows of labels.size() + 1 columns.
  std::vector<std::vector<uint32_t>> counts;
};

// std::invalid_argument for no panel, no label, or counts of another shape.
std::vector<uint8_t> RenderConfusionPng(const std::vector<std::string>& labels,
                                        const std::vector<ConfusionPanel>& panels);
// Written atomically (core/atomic_file.h); IoError on failure.
void WriteConfusionPng(const std::string& path, const std::vector<std::string>& labels,
                       const std::vector<ConfusionPanel>& panels);

}  // namespace evermap::exporting

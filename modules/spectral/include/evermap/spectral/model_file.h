// FreMEn model files (`*.fre`): one uniform or non-uniform model in the
// evermap container (kind "FREM", checksummed chunks, atomic save). The model
// chunk is "UNIF" or "NUNI"; loading validates the container and then every
// field of the model, and fails with a DataError naming the file.
#pragma once

#include <string>
#include <variant>

#include "evermap/spectral/nonuniform_model.h"
#include "evermap/spectral/uniform_model.h"

namespace evermap::spectral {

using Model = std::variant<UniformModel, NonUniformModel>;

inline constexpr uint32_t kModelFileVersion = 1;

// "uniform" or "nonuniform".
const char* KindName(const Model& model);

// Writes atomically (temporary file, fsync, rename).
void SaveModel(const std::string& path, const Model& model);
Model LoadModel(const std::string& path);

// The encoded file, and its parse (for tests and fuzzing without files).
std::vector<uint8_t> EncodeModel(const Model& model);
Model DecodeModel(std::span<const uint8_t> bytes, const std::string& source_name);

}  // namespace evermap::spectral

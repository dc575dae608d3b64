#include "evermap/spectral/model_file.h"

#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"

namespace evermap::spectral {
namespace {

constexpr FourCC kKind("FREM");
constexpr FourCC kUniform("UNIF");
constexpr FourCC kNonUniform("NUNI");

ContainerWriter Writer(const Model& model) {
  ContainerWriter writer(kKind, kModelFileVersion);
  ByteWriter payload;
  if (const auto* u = std::get_if<UniformModel>(&model)) {
    u->Serialize(payload);
    writer.Add(kUniform, std::move(payload));
  } else {
    std::get<NonUniformModel>(model).Serialize(payload);
    writer.Add(kNonUniform, std::move(payload));
  }
  return writer;
}

Model FromContainer(const Container& file) {
  const bool uniform = file.Has(kUniform);
  const bool nonuniform = file.Has(kNonUniform);
  if (uniform == nonuniform) {
    throw DataError(file.source_name() +
                    ": expected exactly one model chunk (\"UNIF\" or \"NUNI\")");
  }
  ByteReader reader = file.Reader(uniform ? kUniform : kNonUniform);
  Model model = uniform ? Model(UniformModel::Deserialize(reader))
                        : Model(NonUniformModel::Deserialize(reader));
  reader.ExpectEnd();
  return model;
}

}  // namespace

const char* KindName(const Model& model) {
  return std::holds_alternative<UniformModel>(model) ? "uniform" : "nonuniform";
}

void SaveModel(const std::string& path, const Model& model) { Writer(model).WriteFile(path); }

Model LoadModel(const std::string& path) {
  return FromContainer(Container::ReadFile(path, kKind, kModelFileVersion));
}

std::vector<uint8_t> EncodeModel(const Model& model) { return Writer(model).Serialize(); }

Model DecodeModel(std::span<const uint8_t> bytes, const std::string& source_name) {
  return FromContainer(Container::Parse(bytes, source_name, kKind, kModelFileVersion));
}

}  // namespace evermap::spectral

#include "render/textures.h"

#include "render/texture_patterns.h"

namespace evermap::sim::render {

PreparedMaterial PrepareMaterial(const Material& material) {
  using namespace patterns;
  PreparedMaterial p;
  p.m = material;
  const std::uint32_t seed = material.seed;
  p.seed_mix = Mix32(seed);
  switch (material.texture) {
    case Texture::kPaint: p.aux_mix = Mix32(seed ^ 0xa11ceU); break;
    case Texture::kCarpet: p.aux_mix = Mix32(seed + 7U); break;
    case Texture::kBooks: p.aux_mix = Mix32(seed ^ 0xb00cU); break;
    case Texture::kPoster:
      p.aux_mix = Mix32(PosterSeed(seed));
      p.background = PosterBackground(material);
      break;
    case Texture::kScreen: p.windows = ScreenWindows(seed); break;
    case Texture::kCardboard: p.label_faces = LabelFaces(seed); break;
    default: break;
  }
  return p;
}

SurfaceSample EvaluateTexture(const PreparedMaterial& m, const FaceCoords& c) {
  SurfaceSample s;
  EvaluateTextureN(m, c, &c.u, &c.v, 1, &s);
  return s;
}

void EvaluateTextureN(const PreparedMaterial& m, const FaceCoords& face, const float* u, const float* v, int n,
                      SurfaceSample* out) {
  using namespace patterns;
  switch (m.m.texture) {
    case Texture::kPlain:
      for (int k = 0; k < n; ++k) out[k] = SurfaceSample{m.m.albedo, false};
      break;
    case Texture::kPaint: PaintN(m, face, u, v, n, out); break;
    case Texture::kWood: WoodN(m, face, u, v, n, out); break;
    case Texture::kFabric: FabricN(m, face, u, v, n, out); break;
    case Texture::kCarpet: CarpetN(m, face, u, v, n, out); break;
    case Texture::kCeiling: CeilingN(m, face, u, v, n, out); break;
    case Texture::kBooks: BooksN(m, face, u, v, n, out); break;
    case Texture::kPoster: PosterN(m, face, u, v, n, out); break;
    case Texture::kWindow: WindowN(m, face, u, v, n, out); break;
    case Texture::kMetal: MetalN(m, face, u, v, n, out); break;
    case Texture::kScreen: ScreenN(m, face, u, v, n, out); break;
    case Texture::kFoliage: FoliageN(m, face, u, v, n, out); break;
    case Texture::kSkin: SkinN(m, face, u, v, n, out); break;
    case Texture::kCardboard: CardboardN(m, face, u, v, n, out); break;
  }
}

}  // namespace evermap::sim::render

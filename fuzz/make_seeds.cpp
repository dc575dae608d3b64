// Writes the seed corpus of every fuzz target (fuzz/seeds/<target>/) with
// evermap's own writers, from small synthetic data, deterministically (every
// generator seeded). Run once by hand when a format changes (see
// fuzz/seeds/README.md):
//   build/fuzz/fuzz_make_seeds fuzz/seeds
// Each seed is a valid file (or payload) of its format, kept to a few KB so
// that the ctest replays and mutates it quickly.
#include <mrpt/obs/CObservationOdometry.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "evermap/core/byte_io.h"
#include "evermap/core/container.h"
#include "evermap/core/error.h"
#include "evermap/core/time.h"
#include "evermap/io/rawlog_writer.h"
#include "evermap/map/graph_file.h"
#include "evermap/map/map_bundle.h"
#include "evermap/spectral/model_file.h"
#include "evermap/temporal/feature_place_file.h"
#include "evermap/temporal/place_map.h"
#include "evermap/temporal/temporal_map.h"
#include "evermap/vision/spherical_view.h"
#include "feature_scene.h"
#include "node_codec.h"
#include "store_fixtures.h"
#include "synthetic_place.h"

namespace {

namespace fs = std::filesystem;
using namespace evermap;

fs::path g_root;

void Write(const std::string& target, const std::string& name, std::span<const uint8_t> bytes) {
  const fs::path dir = g_root / target;
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw IoError("cannot write " + (dir / name).string());
  std::printf("%-14s %-24s %6zu bytes\n", target.c_str(), name.c_str(), bytes.size());
}
void WriteText(const std::string& target, const std::string& name, const std::string& text) {
  Write(target, name, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}
std::vector<uint8_t> ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

vision::SphericalView SmallView(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto camera = vision::EquirectCamera::SquarePixels(256, 80);
  std::vector<vision::ViewKeypoint> keypoints;
  vision::DescriptorMatrix descriptors(vision::DescriptorKind::kBinary, 32);
  for (int i = 0; i < n; ++i) {
    vision::ViewKeypoint k;
    k.pixel = {static_cast<double>(rng() % 256), static_cast<double>(rng() % 80)};
    k.response = 1e-3f;
    k.octave = static_cast<int>(rng() % 3);
    k.size_px = 31.0f;
    keypoints.push_back(k);
    std::vector<uint8_t> row(32);
    for (uint8_t& b : row) b = static_cast<uint8_t>(rng());
    descriptors.AppendBinary(row);
  }
  return vision::SphericalView(camera, vision::DetectorKind::kOrbUpright, std::move(keypoints),
                               std::move(descriptors));
}

void MapSeeds() {
  testing::SyntheticMapSpec spec;
  spec.nodes = 3;
  spec.features_per_node = 6;
  spec.days = 2;
  spec.seed = 7;
  const map::HybridMap m = testing::MakeSyntheticMap(spec);
  const fs::path tmp = fs::temp_directory_path() / ("evermap-seeds-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  map::SaveBundle(m, (tmp / "office.evmap").string());
  const fs::path bundle = tmp / "office.evmap";
  Write("node", "nodes.evmn", ReadBytes(bundle / "nodes.evmn"));
  Write("node", "map.evmm", ReadBytes(bundle / "map.evmm"));
  ByteWriter node;
  map::internal::EncodeNode(m.nodes.begin()->second, node);
  Write("node", "node.payload", node.bytes());
  // The save time is the one field that differs between runs: fix it.
  std::vector<uint8_t> manifest = ReadBytes(bundle / "manifest.json");
  std::string text(manifest.begin(), manifest.end());
  const size_t at = text.find("\"saved_utc\": \"");
  if (at == std::string::npos) throw DataError("manifest.json without saved_utc");
  const size_t begin = at + 14, end = text.find('"', begin);
  text.replace(begin, end - begin, "2026-12-01T12:00:00.000Z");
  WriteText("manifest", "manifest.json", text);
  Write("graph", "bundle.graph", ReadBytes(bundle / "graph.graph"));
  fs::remove_all(tmp);
  WriteText("graph", "toro.graph",
            "# VERTEX2 / EDGE2 (TORO names), a FIX line and comments\n"
            "VERTEX2 0 0 0 0\nVERTEX2 1 1.5 0.25 0.1\n% a comment\nVERTEX2 2 3 0.5 -0.2\n"
            "EDGE2 0 1 1.5 0.25 0.1 100 0 100 50 0 0\n"
            "EDGE2 1 2 1.5 0.25 -0.3 100 0 100 50 0 0\n"
            "// last\nEDGE2 0 2 3 0.5 -0.2 10 0 10 5 0 0\nFIX 1\n");
  WriteText("graph", "g2o.graph",
            "VERTEX_SE2 5 0 0 0\nVERTEX_SE2 7 2 0 1.5707963267948966\n"
            "EDGE_SE2 5 7 2 0 1.5707963267948966 200 1 0 200 0 80\n");
}

void TemporalMapSeeds() {
  temporal::OctreeOptions o;
  o.resolution_m = 1.0;
  temporal::TemporalMap map;
  map.octree = o;
  temporal::PlaceMapBuilder b({"kitchen", {1.0, 2.0, 0.5}}, o);
  b.SetReference({Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(4, 5, 6)});
  for (int h = 0; h < 24 * 4; h += 2) {
    const Ticks t = temporal::testing::Monday() + Ticks{h} * 3600 * kTicksPerSecond;
    b.Insert(t, Eigen::Vector3f(0, 0, 1), temporal::testing::SyntheticScan(t));
  }
  map.places.push_back(b.Finish());
  Write("temporal_map", "kitchen.evtm", temporal::SerializeTemporalMap(map));
  temporal::TemporalMap empty;
  empty.octree = o;
  Write("temporal_map", "no-places.evtm", temporal::SerializeTemporalMap(empty));
}

void FeaturePlaceSeeds() {
  using namespace temporal::testing;
  std::mt19937_64 rng(4);
  auto scene = RandomFeatures(4, Presence::kAlways, rng);
  const auto office = RandomFeatures(3, Presence::kOfficeHours, rng);
  scene.insert(scene.end(), office.begin(), office.end());
  ObservationNoise noise;
  noise.clutter = 1;
  for (const bool fit : {false, true}) {
    temporal::FeaturePlaceMap map;
    map.AddPlace({"kitchen", {1.0, 2.0, 0.5}});
    for (double h = 0; h < 24; h += 2.0) {
      const Ticks t = At(0, h);
      map.AddObservation(0, t, Observe(scene, t, rng, noise));
    }
    if (!fit) {
      Write("feature_place", "timelines.evpl", temporal::SerializeFeaturePlaceMap(map));
      continue;
    }
    map.Fit();
    temporal::PlaceImage image;
    image.place = "kitchen";
    image.stamp = At(0, 22);
    image.camera = vision::PinholeIntrinsics::FromHfov(4, 3, 1.0);
    image.channels = 3;
    image.pixels.assign(4 * 3 * 3, 0);
    for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>(17 * i);
    Write("feature_place", "fitted-image.evpl", temporal::SerializeFeaturePlaceFile(map, {image}));
  }
}

void SpectralSeeds() {
  std::vector<spectral::SampleState> samples;
  for (int i = 0; i < 96; ++i) {
    const bool day = (i % 24) >= 9 && (i % 24) < 17;
    samples.push_back(i == 40 ? spectral::SampleState::kUnknown
                              : (day ? spectral::SampleState::kOne : spectral::SampleState::kZero));
  }
  const spectral::UniformModel uniform = spectral::UniformModel::Fit(0.0, 3600.0, samples);
  const std::vector<uint8_t> file = spectral::EncodeModel(spectral::Model(uniform));
  Write("model", "uniform.fre", file);
  ByteWriter payload;
  uniform.Serialize(payload);
  Write("model", "uniform.payload", payload.bytes());
  Write("container", "uniform.fre", file);
  ContainerWriter c(FourCC("EVTM"), 1);
  ByteWriter data;
  data.U32(7);
  data.VarI64(-3);
  data.VarU64(2);
  for (int i = 0; i < 2; ++i) {
    data.U8(static_cast<uint8_t>(i));
    data.F64(0.5 * i);
  }
  data.String("name");
  data.F64Vector(std::vector<double>{1.0, 2.0});
  data.Bool(true);
  data.F32(1.5f);
  c.Add(FourCC("DATA"), std::move(data));
  c.Add(FourCC("MORE"), std::vector<uint8_t>{1, 2, 3});
  Write("container", "two-chunks.evtm", c.Serialize());

  WriteText("timeline", "pairs.txt",
            "# t s\n0 0\n3600 0\n7200 1\n10800 0.5\n\n14400 1 # comment\n18000 0\n");
  WriteText("timeline", "grid.txt", "0\n1\n?\n1\n0\n0.25\n1\n");
}

void VisionSeeds() {
  const vision::SphericalView view = SmallView(5, 3);
  Write("view", "five.evsv", vision::SerializeViewFile(view));
  ByteWriter payload;
  vision::EncodeView(view, payload);
  Write("view", "five.payload", payload.bytes());
}

void IniSeeds(const fs::path& source_dir) {
  for (const char* name : {"spectral.ini", "rawlog.ini", "places.ini", "temporal.ini"}) {
    Write("ini", name, ReadBytes(source_dir / "ini" / name));
  }
  WriteText("ini", "typed.ini",
            "# every typed getter of fuzz_ini\n[s]\na = 12.5\nb_deg = -90\nlist = 1, 2.5, 3\n"
            "[t]\nflag = true\nchoice = grid\nn = 7\nexpr = $eval{2*3}\n");
}

void RawlogSeeds() {
  const fs::path path = g_root / "rawlog" / "odometry.rawlog";
  fs::create_directories(path.parent_path());
  io::RawlogWriter writer(path.string());
  for (int i = 0; i < 3; ++i) {
    mrpt::obs::CObservationOdometry odo;
    odo.sensorLabel = "ODOMETRY";
    odo.timestamp = mrpt::Clock::fromDouble(1.8e9 + i);
    odo.odometry = mrpt::poses::CPose2D(0.5 * i, 0.1 * i, 0.05 * i);
    writer.Write(odo);
  }
  writer.Commit();
  std::printf("%-14s %-24s %6ju bytes\n", "rawlog", "odometry.rawlog", static_cast<uintmax_t>(fs::file_size(path)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds <fuzz/seeds directory>\n");
    return 2;
  }
  g_root = argv[1];
  const fs::path source_dir = EVERMAP_SOURCE_DIR;
  MapSeeds();
  TemporalMapSeeds();
  FeaturePlaceSeeds();
  SpectralSeeds();
  VisionSeeds();
  IniSeeds(source_dir);
  RawlogSeeds();
  return 0;
}

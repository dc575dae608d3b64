// `evermap vision match | features`: relative pose between two panoramas and
// a picture of the features of one (modules/vision).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app_context.h"
#include "evermap/core/atomic_file.h"
#include "evermap/core/error.h"
#include "evermap/core/ini.h"
#include "evermap/core/options.h"
#include "evermap/core/options_file.h"
#include "evermap/core/text.h"
#include "evermap/export/feature_drawing.h"
#include "evermap/export/image_file.h"
#include "evermap/vision/angles.h"
#include "evermap/vision/equirect_camera.h"
#include "evermap/vision/features.h"
#include "evermap/vision/matching.h"
#include "evermap/vision/relative_pose.h"
#include "evermap/vision/view_shortlist.h"
#include "evermap/vision/yaw_histogram.h"

namespace evermap::app {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// ---- configuration and images --------------------------------------------
struct VisionConfig {
  std::optional<vision::EquirectCamera> camera;  // [vision_camera]; else from the image size
  vision::FeatureOptions features;
  vision::MatchOptions matching;
  vision::YawHistogramOptions yaw;
  vision::RelativePoseOptions pose;
};

VisionConfig LoadVisionConfig(const std::string& ini_path) {
  VisionConfig c;
  config::OptionsFile(ini_path)
      .Read("vision_camera", [&](const config::IniSection& s) { c.camera = vision::EquirectCamera::FromConfig(s); })
      .Read("vision_features", c.features)
      .Read("vision_matching", c.matching)
      .Read("vision_yaw_histogram", c.yaw)
      .Read("vision_relative_pose", c.pose)
      // One-against-many matching (localisation) only, not these pairwise commands.
      .Accept<vision::ShortlistOptions>("vision_shortlist")
      .Finish();
  return c;
}

cv::Mat ReadImage(const std::string& path, int flags) {
  const std::vector<uint8_t> bytes = ReadFileBytes(path, uint64_t{1} << 31, "an image file");
  cv::Mat image;
  try {
    image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1,
                                 const_cast<uint8_t*>(bytes.data())),
                         flags);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    throw DataError(path + ": not a readable image (expected PNG, JPEG, BMP, TIFF or PNM)");
  }
  if (image.depth() != CV_8U) throw DataError(path + ": expected an 8-bit image");
  return image;
}

// The configured camera, or (no [vision_camera]) the full-width
// equirectangular model of the image: square pixels when H <= W / 2, the whole
// sphere otherwise.
vision::EquirectCamera CameraFor(const VisionConfig& config, const cv::Mat& image,
                                 const std::string& path) {
  if (config.camera) {
    if (config.camera->width() != image.cols || config.camera->height() != image.rows) {
      throw DataError(path + ": image is " + std::to_string(image.cols) + " x " +
                      std::to_string(image.rows) + " but [vision_camera] says " +
                      std::to_string(config.camera->width()) + " x " +
                      std::to_string(config.camera->height()));
    }
    return *config.camera;
  }
  if (image.cols < 8 || image.rows < 4) {
    throw DataError(path + ": image of " + std::to_string(image.cols) + " x " +
                    std::to_string(image.rows) + " is too small for a panorama");
  }
  return image.rows <= image.cols / 2
             ? vision::EquirectCamera::SquarePixels(image.cols, image.rows)
             : vision::EquirectCamera::FullSphere(image.cols, image.rows);
}

vision::ImageView View(const cv::Mat& m) {
  return {m.data, m.cols, m.rows, m.channels(), m.step[0]};
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// ---- match -----------------------------------------------------------------
struct MatchArgs {
  std::string reference;
  std::string query;
  std::string ini;
  std::string model;
  bool json = false;
};

void RunMatch(const MatchArgs& a, AppContext& ctx) {
  VisionConfig config = LoadVisionConfig(a.ini);
  if (!a.model.empty()) {
    config.pose.model = a.model == "general" ? vision::PoseModel::kGeneral : vision::PoseModel::kPlanar;
  }
  const cv::Mat img_a = ReadImage(a.reference, cv::IMREAD_GRAYSCALE);
  const cv::Mat img_b = ReadImage(a.query, cv::IMREAD_GRAYSCALE);
  const vision::EquirectCamera cam_a = CameraFor(config, img_a, a.reference);
  const vision::EquirectCamera cam_b = CameraFor(config, img_b, a.query);

  const auto start = Clock::now();
  vision::FeatureExtractor extractor(config.features);
  const vision::SphericalView view_a = extractor.Extract(View(img_a), cam_a);
  const vision::SphericalView view_b = extractor.Extract(View(img_b), cam_b);
  const double features_ms = MsSince(start);
  auto t = Clock::now();
  const std::vector<vision::Match> matches =
      vision::MatchDescriptors(view_b.descriptors(), view_a.descriptors(), config.matching);
  const double matching_ms = MsSince(t);
  t = Clock::now();
  std::mt19937_64 rng(config.pose.seed);
  const vision::RelativePose pose =
      vision::EstimateRelativePose(view_a, view_b, matches, config.pose, rng);
  const double pose_ms = MsSince(t);
  const vision::YawEstimate yaw = vision::EstimateYaw(view_a, view_b, matches, config.yaw);
  const double total_ms = MsSince(start);
  ctx.logger.Info("relative pose: " + std::string(vision::PoseStatusName(pose.status)));

  nlohmann::json j;
  j["reference"] = a.reference;
  j["query"] = a.query;
  j["features"] = {{"reference", view_a.size()}, {"query", view_b.size()}};
  j["matches"] = matches.size();
  j["model"] = vision::PoseModelName(config.pose.model);
  j["status"] = vision::PoseStatusName(pose.status);
  j["inliers"] = pose.inliers;
  j["pose_inliers"] = pose.pose_inliers;
  j["rotation_inliers"] = pose.rotation_inliers;
  j["yaw_deg"] = pose.yaw_rad ? nlohmann::json(vision::RadToDeg(*pose.yaw_rad)) : nlohmann::json();
  if (pose.rotation) {
    const Eigen::Matrix3d& r = *pose.rotation;
    j["rotation"] = {Vec(r.row(0)), Vec(r.row(1)), Vec(r.row(2))};
    const Eigen::AngleAxisd aa(r);
    j["axis_angle"] = {{"axis", Vec(aa.axis())}, {"angle_deg", vision::RadToDeg(aa.angle())}};
  } else {
    j["rotation"] = nullptr;
    j["axis_angle"] = nullptr;
  }
  j["translation_direction"] = pose.translation ? Vec(*pose.translation) : nlohmann::json();
  j["rms_error_deg"] = vision::RadToDeg(pose.rms_error_rad);
  j["yaw_histogram"] = {
      {"status", vision::YawStatusName(yaw.status)},
      {"yaw_deg", yaw.yaw_rad ? nlohmann::json(vision::RadToDeg(*yaw.yaw_rad)) : nlohmann::json()},
      {"inliers", yaw.inliers}};
  j["time_ms"] = {{"features", features_ms},
                  {"matching", matching_ms},
                  {"pose", pose_ms},
                  {"total", total_ms}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << a.reference << ": " << view_a.size() << " features; " << a.query << ": "
            << view_b.size() << " features; " << matches.size() << " matches\n";
  std::cout << "status: " << vision::PoseStatusName(pose.status) << " (" << j["model"].get<std::string>()
            << " model), " << pose.inliers << " inliers (pose " << pose.pose_inliers << ", rotation "
            << pose.rotation_inliers << "), rms " << FormatFixed(vision::RadToDeg(pose.rms_error_rad), 3)
            << " deg\n";
  std::cout << "yaw: "
            << (pose.yaw_rad ? FormatFixed(vision::RadToDeg(*pose.yaw_rad), 3) + " deg" : "no estimate")
            << " (yaw histogram: "
            << (yaw.yaw_rad ? FormatFixed(vision::RadToDeg(*yaw.yaw_rad), 3) + " deg"
                            : std::string(vision::YawStatusName(yaw.status)))
            << ")\n";
  if (pose.rotation) {
    const Eigen::AngleAxisd aa(*pose.rotation);
    std::cout << "rotation: axis (" << FormatFixed(aa.axis().x(), 4) << ", " << FormatFixed(aa.axis().y(), 4)
              << ", " << FormatFixed(aa.axis().z(), 4) << "), angle "
              << FormatFixed(vision::RadToDeg(aa.angle()), 3) << " deg\n";
  }
  std::cout << "translation direction: "
            << (pose.translation ? "(" + FormatFixed(pose.translation->x(), 4) + ", " +
                                       FormatFixed(pose.translation->y(), 4) + ", " +
                                       FormatFixed(pose.translation->z(), 4) + ")"
                                 : std::string("none"))
            << "\n";
  std::cout << "time: features " << FormatFixed(features_ms, 1) << " ms, matching "
            << FormatFixed(matching_ms, 1) << " ms, pose " << FormatFixed(pose_ms, 1) << " ms, total "
            << FormatFixed(total_ms, 1) << " ms\n";
}

// ---- features --------------------------------------------------------------
struct FeaturesArgs {
  std::string image;
  std::string output;
  std::string ini;
  bool json = false;
};

std::string ImageExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp") return ext;
  throw UsageError("-o " + path + ": expected a .png, .jpg, .jpeg or .bmp file name");
}

void RunFeatures(const FeaturesArgs& a, AppContext& ctx) {
  const VisionConfig config = LoadVisionConfig(a.ini);
  const std::string ext = a.output.empty() ? "" : ImageExtension(a.output);
  const cv::Mat colour = ReadImage(a.image, cv::IMREAD_COLOR);
  cv::Mat grey;
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  const vision::EquirectCamera camera = CameraFor(config, grey, a.image);
  const auto start = Clock::now();
  vision::FeatureExtractor extractor(config.features);
  const vision::SphericalView view = extractor.Extract(View(grey), camera);
  const double ms = MsSince(start);

  if (!a.output.empty()) {
    exporting::WriteImage(a.output, exporting::DrawFeatures(colour, view), ext);
    ctx.logger.Info("features drawn to " + a.output);
  }
  nlohmann::json j = {{"image", a.image},
                      {"width", grey.cols},
                      {"height", grey.rows},
                      {"detector", vision::DetectorKindName(config.features.detector)},
                      {"features", view.size()},
                      {"output", a.output.empty() ? nlohmann::json() : nlohmann::json(a.output)},
                      {"time_ms", ms}};
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << a.image << ": " << view.size() << " " << j["detector"].get<std::string>()
              << " features in " << FormatFixed(ms, 1) << " ms"
              << (a.output.empty() ? "" : ", drawn to " + a.output) << "\n";
  }
}

}  // namespace

void AddVisionCommands(CLI::App& root, AppContext& ctx) {
  auto* group = root.add_subcommand("vision", "Panoramic features and relative pose of panoramas");
  group->require_subcommand(1);

  auto match_args = std::make_shared<MatchArgs>();
  auto* match = group->add_subcommand(
      "match", "Match two equirectangular panoramas: matches, inliers, yaw, rotation, translation "
               "direction (of B relative to A)");
  match->add_option("A", match_args->reference, "Reference panorama (view A)")
      ->required()
      ->type_name("IMAGE");
  match->add_option("B", match_args->query, "Query panorama (view B)")->required()->type_name("IMAGE");
  match->add_option("--model", match_args->model, "Pose model, overrides the INI: planar or general")
      ->check(CLI::IsMember({"planar", "general"}));
  AddIniOption(*match, match_args->ini, "[vision_camera], [vision_features], [vision_matching], "
                                        "[vision_yaw_histogram], [vision_relative_pose], e.g. ini/vision.ini");
  AddJsonFlag(*match, match_args->json);
  match->callback([match_args, &ctx] { RunMatch(*match_args, ctx); });

  auto features_args = std::make_shared<FeaturesArgs>();
  auto* features = group->add_subcommand("features", "Extract the features of a panorama and draw them");
  ctx.Reads(features->add_option("IMAGE", features_args->image, "Equirectangular panorama")
                ->required()
                ->type_name("IMAGE"));
  ctx.Writes(AddOutputOption(*features, features_args->output,
                             "Image to write with the features drawn (.png, .jpg, .bmp), blue weak to red strong",
                             /*required=*/false));
  ctx.Reads(AddIniOption(*features, features_args->ini, "[vision_camera], [vision_features], e.g. ini/vision.ini"));
  AddJsonFlag(*features, features_args->json);
  features->callback([features_args, &ctx] { RunFeatures(*features_args, ctx); });
}

}  // namespace evermap::app

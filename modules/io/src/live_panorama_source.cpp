#include "evermap/io/live_panorama_source.h"

#include <exception>
#include <stdexcept>
#include <utility>

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CObservationImage.h>

#include "evermap/core/text.h"

namespace evermap::io {

LivePanoramaSource::LivePanoramaSource(LiveConfig config, LiveSourceOptions options, std::string label)
    : label_(std::move(label)) {
  options.stop_requested = [this, user = std::move(options.stop_requested)] {
    return stop_.load() || (user && user());
  };
  source_ = std::make_unique<LiveSource>(std::move(config), std::move(options));
}

LivePanoramaSource::~LivePanoramaSource() { Stop(); }

void LivePanoramaSource::Start() {
  if (started_) throw std::logic_error("LivePanoramaSource::Start called twice");
  started_ = true;
  thread_ = std::thread([this] { RunSource(); });
}

void LivePanoramaSource::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void LivePanoramaSource::RunSource() {
  try {
    source_->Run([this](const SourceItem& item) {
      const auto* image = dynamic_cast<const mrpt::obs::CObservationImage*>(item.observation);
      if (image == nullptr || image->sensorLabel != label_) return;
      // The source's object is only valid during this call, and CImage
      // copies are shallow: the control thread gets pixels of its own. An
      // image the driver saved externally is loaded now, while MRPT's image
      // path base is the recording's (the source restores it when it ends).
      auto copy = std::make_shared<mrpt::obs::CObservationImage>(*image);
      if (image->image.isExternallyStored()) {
        mrpt::img::CImage loaded;
        if (!loaded.loadFromFile(image->image.getExternalStorageFileAbsolutePath())) {
          ++unreadable_;
          return;
        }
        copy->image = std::move(loaded);
      } else {
        copy->image = image->image.makeDeepCopy();
      }
      const uint64_t sequence = panoramas_.load() + 1;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        latest_ = Panorama{std::move(copy), image->timestamp.time_since_epoch().count(), sequence};
      }
      panoramas_ = sequence;
    });
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = source_->Name() + ": " + Printable(e.what());
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    failure_ = source_->Name() + ": unknown error";
  }
  finished_ = true;
}

std::optional<Panorama> LivePanoramaSource::Latest() {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::optional<std::string> LivePanoramaSource::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

}  // namespace evermap::io

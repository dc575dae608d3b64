#include "evermap/io/rawlog_source.h"

#include <mrpt/img/CImage.h>
#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>

#include <exception>

#include "evermap/core/error.h"
#include "evermap/core/text.h"
#include "evermap/io/images_directory.h"
#include "evermap/io/rawlog_reader.h"

namespace evermap::io {
namespace {

// `<file>: entry N: CObservationImage "PANO"`.
std::string Where(const std::string& path, uint64_t entry, const mrpt::obs::CObservation& obs) {
  std::string name = obs.GetRuntimeClass()->className;
  if (const auto colon = name.rfind("::"); colon != std::string::npos) name = name.substr(colon + 2);
  return path + ": entry " + std::to_string(entry) + ": " + name + " \"" + Printable(obs.sensorLabel) + "\"";
}

// MRPT's message without its exception frame: the line that says what failed.
std::string MrptReason(const std::exception& e) {
  const std::string text = e.what();
  const size_t at = text.find("Error loading externally-stored image");
  const size_t begin = at == std::string::npos ? 0 : at;
  std::string line = text.substr(begin, text.find('\n', begin) - begin);
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return Printable(line);
}

}  // namespace

void RawlogSource::Produce(Emitter& out) {
  const ImagesDirectory images = DetectImagesDirectory(path_);
  const ScopedImagesPathBase base(images.path);  // restored at every way out
  ReadObservations(
      path_, options_,
      [&](uint64_t entry, const std::shared_ptr<mrpt::obs::CObservation>& obs) {
        try {
          out.Observation(entry, *obs);
        } catch (const std::exception& e) {
          // The pipeline needed pixels MRPT could not load (lazily, so only
          // now): say which file, instead of MRPT's exception or a message
          // that names neither the rawlog nor the entry.
          if (const auto missing = MissingExternalImage(*obs)) {
            throw DataError(Where(path_, entry, *obs) + ": its external image " + *missing + " does not exist" +
                            (images.exists ? "" : " (there is no images folder " + images.path + ")"));
          }
          if (dynamic_cast<const mrpt::img::CExceptionExternalImageNotFound*>(&e) != nullptr) {
            throw DataError(Where(path_, entry, *obs) + ": cannot load its external image: " + MrptReason(e));
          }
          throw;
        }
      },
      [&](uint64_t entry, const mrpt::obs::CAction& action) { out.Action(entry, action); },
      max_entries_);
}

}  // namespace evermap::io

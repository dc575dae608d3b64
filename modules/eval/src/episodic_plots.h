// The plots of the episodic report (episodic_report.h lists them). Private
// to the eval module.
#pragma once

#include <string>

#include "evermap/eval/episodic_experiment.h"

namespace evermap::eval::detail {

void WriteSimilarityPlot(const EpisodicResult& result, const sim::World& world, const std::string& parcel_object,
                         const std::string& dir);
void WriteLengthPlot(const EpisodicResult& result, const sim::World& world, const std::string& parcel_object,
                     const std::string& dir);
void WriteMemoryPlot(const EpisodicResult& result, const std::string& dir);
// trajectories.png, and parcel.png when some run met the parcel (returns whether).
bool WriteTrajectoryPlots(const EpisodicResult& result, const sim::World& world, const std::string& parcel_object,
                          const std::string& dir);

}  // namespace evermap::eval::detail

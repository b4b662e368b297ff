#pragma once
/// \file CaseReports.hpp
/// \brief jumpSample's three reports (jump, dam break, tank) on the sampled write times: the
/// checks of sampling::Report and the series written beside it. Internal to jumpSample.

#include "SampleSettings.hpp"

#include "sampling/DepthProfile.hpp"
#include "sampling/Report.hpp"
#include "sampling/TankAnalysis.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcsph::jumpSample {

/// One sampled write time.
struct Sampled {
    Scalar t = 0;
    std::string name;
    sampling::DepthProfile profile;
    std::vector<Scalar> probes;
    Scalar qIn = 0, qUpstream = 0, qOut = 0; // jump
    std::size_t belowBed = 0;
    std::size_t nonWall = 0;
    sampling::TankMeasures tank;             // tank
};

/// Conjugate depths, toe, discharges and lost particles over the window; toeSeries gets
/// the toe position at every sampled time.
void jumpReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, const std::filesystem::path& caseDir,
                sampling::Report& r, std::vector<Scalar>& toeSeries);

/// Bore speed and height against Stoker; frontSeries gets the front at every sampled time.
void damBreakReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                    const std::vector<std::size_t>& window, sampling::Report& r,
                    std::vector<Scalar>& frontSeries);

/// Still water: velocities, hydrostatic pressure and the level over the window.
void tankReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, sampling::Report& r);

} // namespace wcsph::jumpSample

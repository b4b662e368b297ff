#pragma once
/// \file CaseReports.hpp
/// \brief jumpSample's three reports (jump, dam break, tank) on the sampled write times: the
/// checks of sampling::Report and the series written beside it. Internal to jumpSample.

#include "SampleSettings.hpp"

#include "sampling/DepthProfile.hpp"
#include "sampling/FlowMeasures.hpp"
#include "sampling/Report.hpp"
#include "sampling/SurfaceStatistics.hpp"
#include "sampling/TankAnalysis.hpp"
#include "sampling/WallDistance.hpp"

#include <filesystem>
#include <limits>
#include <optional>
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
    // jump: the closest fluid particle to a wall (every time), and at the window times the
    // top-layer velocity and the squared pressure deviation, binned on the profile probes.
    sampling::WallDistance wall;
    sampling::BinnedSums surfaceU;
    sampling::BinnedSums pressureDeviation;
    // jump: the upstream and downstream ranges from the particles themselves (basins).
    sampling::ReachSection upstream, downstream;
    sampling::ReachSection contracted; ///< a gate: 1 to 3 openings past it
};

/// The files of a jump report besides report.dat.
struct JumpFiles {
    std::vector<Scalar> toe;    ///< toe at every sampled time (toe.dat)
    std::string meanSurface;    ///< meanSurface.dat
    std::string rollerProfile;  ///< rollerProfile.dat
    bool undular = false;       ///< the toe is the first crest (else the first rise)
};

/// Conjugate depths, toe, discharges, the jump's structure (roller, jump length, Hager's
/// profile, head loss, regime, toe oscillation, surface fluctuation, pressure noise) and
/// lost particles over the window; 'values' gets the figures of reportValues.dat.
void jumpReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, const std::filesystem::path& caseDir,
                sampling::Report& r, sampling::ReportValues& values, JumpFiles& files);

/// The counters the solver writes in <time>/uniform/buffers.
struct Buffers {
    Label created = 0, removed = 0, backflow = 0;
    Scalar massIn = 0, massOut = 0;
    /// The tailgate's outflow velocity at that time [m/s]; NaN without a tailgate.
    Scalar outflowVelocity = std::numeric_limits<Scalar>::quiet_NaN();
};
/// <timeDir>/uniform/buffers, when it exists.
std::optional<Buffers> readBuffers(const std::filesystem::path& timeDir);
/// "x = a .. b m".
std::string rangeText(const sampling::XRange& r);
/// "t = a .. b s, n write times".
std::string windowText(const std::vector<Sampled>& samples, const std::vector<std::size_t>& w);

/// Bore speed and height against Stoker; frontSeries gets the front at every sampled time.
void damBreakReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                    const std::vector<std::size_t>& window, sampling::Report& r,
                    std::vector<Scalar>& frontSeries);

/// Still water: velocities, hydrostatic pressure and the level over the window.
void tankReport(const SampleSettings& s, const std::vector<Sampled>& samples,
                const std::vector<std::size_t>& window, sampling::Report& r);

} // namespace wcsph::jumpSample

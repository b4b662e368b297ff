#pragma once
/// \file JumpStructureReport.hpp
/// \brief The jump report's structure sections (roller, jump length, Hager's profile,
/// head loss, regime, toe oscillation, surface fluctuation, pressure noise), the NOTE lines
/// on the ranges, the meanSurface.dat and rollerProfile.dat texts, and the reportValues.dat
/// figures of a jump. Internal to jumpSample; definitions in doc/jumpSample.md.

#include "SampleSettings.hpp"

#include "sampling/JumpAnalysis.hpp"
#include "sampling/JumpStructure.hpp"
#include "sampling/Report.hpp"

#include <string>

namespace wcsph::jumpSample {

/// The sections "Structure of the jump", "Roller profile against Hager", "Head loss",
/// "Toe oscillation", "Free-surface fluctuation" and "Pressure noise".
void structureSections(const SampleSettings& s, const sampling::JumpResult& jr,
                       const sampling::JumpStructure& st, sampling::Report& r);

/// NOTE lines when the upstream range reaches the toe or the downstream range overlaps the
/// jump (h1 or h2 are then not those of the uniform streams).
void rangeNotes(const sampling::JumpParams& jp, const sampling::JumpResult& jr,
                const sampling::JumpStructure& st, sampling::Report& r);

/// meanSurface.dat: x, mean eta, RMS eta, mean surface velocity.
std::string meanSurfaceText(const sampling::JumpStructure& st);

/// rollerProfile.dat: X = (x - toe)/Lr, (eta - h1)/(h2 - h1) and Hager's tanh(1.5 X), for
/// -0.25 <= X <= 2 (a header only when there is no roller).
std::string rollerProfileText(const sampling::JumpStructure& st, const sampling::JumpResult& jr);

/// The jump's figures of reportValues.dat (all but caseName, the bed distance and the
/// target counts, which the caller adds).
void jumpValues(const SampleSettings& s, const sampling::JumpResult& jr,
                const sampling::JumpStructure& st, sampling::ReportValues& values);

} // namespace wcsph::jumpSample

#pragma once
/// \file BasinInput.hpp
/// \brief Reading jumpGenerateDict's bed, blocks and gate into a BasinSpec, and checking the
/// geometry against the case (doc/jumpGenerate.md, "Bed and structures"). Every error is a
/// wcsph::InputError naming the file, the line and the keyword.

#include "generation/GeometrySpecs.hpp"
#include "generation/SolidGeometry.hpp"
#include "io/dictionary/Dictionary.hpp"

#include <memory>
#include <string>
#include <vector>

namespace wcsph::generation {

/// bed, blocks and gate of 'd' (gate only if allowGate); checks each on its own (points,
/// sizes, overhangs). 'warnings' gets what is odd but allowed.
BasinSpec readBasin(const io::Dictionary& d, bool allowGate, Scalar dx, int nWallLayers,
                    std::vector<std::string>& warnings);

/// The case-dependent checks of a channel's basin: the bed level under both buffers, blocks
/// and the gate inside the flume and below the top, the water above the bed.
void checkChannelBasin(const io::Dictionary& d, const ChannelSpec& spec);
/// The same for a tank: blocks inside, water above the bed somewhere, walls above the bed.
void checkTankBasin(const io::Dictionary& d, const TankSpec& spec);

/// The solids of a basin as constant/particleProperties records them (the 'solids'
/// sub-dictionary that jumpGenerate writes), finalised; null when the case has none.
std::unique_ptr<SolidGeometry> readSolids(const io::Dictionary& particleProperties);
/// The 'solids' sub-dictionary of particleProperties for these solids.
io::Dictionary solidsDict(const SolidGeometry& solids);

/// Free discharge under a sluice gate by the energy equation with the contracted depth
/// hc = Cc a: q^2 = 2 g hc^2 (h0 - hc) / (1 - (hc / h0)^2) (Henderson 1966, 6.5), for the
/// upstream depth h0 > hc.
Scalar gateDischarge(Scalar h0, Scalar opening, Scalar contraction, Scalar g);

} // namespace wcsph::generation

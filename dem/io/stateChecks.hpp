#pragma once
// The physical check of what a checkpoint or snapshot holds, on load (issue 17, item 2):
// the checksums (common/hdf5File) catch bytes changed after writing; these catch values
// no run can produce, whatever wrote them (a damaged old file without checksums, a
// bug, a hand-made file). One NaN spreads through the contact forces to its neighbours
// within steps, so a resumed run must never start from one. Every error names the
// file, the dataset, the row (and particle id) and what is wrong; the rules are in
// docs/file-formats.md, "Checks on load".
#include <string>
#include <vector>

#include "dem/config/parameters.hpp"
#include "dem/core/pairHistory.hpp"
#include "dem/core/particles.hpp"
#include "dem/core/snapshot.hpp"

namespace wetgran::dem::io {

// Every value finite; radius, mass (and inertia where stored) > 0; ids unique.
void checkParticleValues(const std::string& file, const Particles& p);

// Every particle inside the cell the file's configuration describes: on the axis side
// of the outer wall and outside the inner one (r_i - d <= r <= r_o + d), above the
// bottom (z >= -d), within the sector (one diameter of tolerance across the seam: the
// engine wraps particles only at list rebuilds), and not above the rough walls' top
// by more than the fill height (the cell is open, but nothing of a run flies that
// high). d is the material's particle diameter.
void checkInsideCell(const std::string& file, const Particles& p, const RunConfig& config);

// Pair histories: finite springs, idLow < idHigh, sorted without repeats (as written),
// idLow a particle of the file, idHigh a particle of the file or a planar wall
// (wallHistoryId, dem/core/pairHistory.hpp).
void checkHistories(const std::string& file, const std::vector<PairHistory>& histories,
                    const Particles& p);

// Snapshot contacts: i != j (indices already checked in range), finite values.
void checkContacts(const std::string& file, const std::vector<ContactRecord>& contacts);

// A file written before the checksums (no root attribute `checksum`): read, with this
// warning on stderr (docs/file-formats.md).
void warnUnverified(const std::string& file, const char* kind);

// Throws "<file>: <where>: <what>" unless `value` is finite (for scalar attributes).
void requireFinite(const std::string& file, const std::string& where, double value);

}  // namespace wetgran::dem::io

#pragma once
// The aircraft model for `tres plot sheet` (silhouettes) and its judged surfaces for `tres run`,
// kept in a binary copy between processes. Loading aircraft.gltf with assimp (dlopen, parse,
// post-processing) is 55 M instructions, 40 % of a whole `tres run` of the static case, and
// building the surfaces' trees and hull 9.5 M; reading either from the copy a few hundred
// thousand.
//
// The copy is used only when it was written by this very tres executable (its GNU build ID:
// any change to the loader's code changes it) from these very glTF bytes; its name carries
// both, and its contents end with their XXH3 checksum. Positions, normals and transforms
// are stored as their bit patterns, so the Model, the judged surfaces, every result and every
// silhouette pixel are identical to loading the glTF (tests/cli/test_startup.cpp). Any problem with the copy (none,
// unreadable, truncated, no build ID) falls back to assimp silently; writing it is best effort.
//
// Where: $TRES_CACHE_DIR, else $XDG_CACHE_HOME/tres, else $HOME/.cache/tres;
// TRES_CACHE_DIR=none turns the copy off.
#include "tres/assets/model.hpp"
#include "tres/judge/clearance.hpp"

namespace tres::cli {

[[nodiscard]] assets::Model aircraft_model();

/// The aircraft's judged surfaces (judge::AircraftSurfaces: the parts' trees and the hull,
/// 1.5-2 ms to build), from the copy, which keeps them too.
[[nodiscard]] judge::AircraftSurfaces judged_surfaces();

}  // namespace tres::cli

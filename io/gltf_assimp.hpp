#pragma once
// The glTF reader proper, through Assimp: linked only into the stillpoint-gltf helper
// (gltf_helper.cpp), never into the stillpoint program (see gltf_reader.hpp for why).

#include <string>

#include "io/gltf_reader.hpp"

namespace stillpoint {

// What read_gltf returns, with every object's `file` left at 0. Throws InputError.
GltfTake read_gltf_assimp(const std::string& path, const std::string& clip = {});

}  // namespace stillpoint

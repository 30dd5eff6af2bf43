// stillpoint-gltf FILE [CLIP]: reads a glTF or FBX take through Assimp (gltf_assimp.hpp), from
// the animation CLIP when given, and writes it to standard output as a glTF stream
// (gltf_stream.hpp), or the error that reading it raised.
// Run by read_gltf (gltf_reader.hpp), not by people. Exit codes: 0 (a take or an error was
// written), 1 (standard output failed), 2 (usage).

#include <exception>
#include <iostream>

#include "io/gltf_assimp.hpp"
#include "io/gltf_stream.hpp"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: stillpoint-gltf FILE.gltf|FILE.glb|FILE.fbx [CLIP] (run by stillpoint)\n";
    return 2;
  }
  try {
    stillpoint::write_gltf_stream(std::cout,
                                  stillpoint::read_gltf_assimp(argv[1], argc == 3 ? argv[2] : ""));
  } catch (const stillpoint::InputError& e) {
    stillpoint::write_gltf_stream_error(std::cout, e);
  } catch (const std::exception& e) {
    stillpoint::write_gltf_stream_error(std::cout, stillpoint::InputError(argv[1], 0, e.what()));
  }
  std::cout.flush();
  return std::cout ? 0 : 1;
}

// Fuzzes the terrain file parser (terrain::parse_terrain_yaml). A bad file must be rejected with
// the std::runtime_error of its reader, which names the file and the key; a terrain that loads must
// answer the plant's contact queries. Anything else escaping, yaml-cpp's own exceptions included
// (they are std::runtime_errors too, but name neither), or any sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <Eigen/Core>
#include <yaml-cpp/exceptions.h>

#include "groove/terrain/terrain_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const groove::terrain::Terrain terrain = groove::terrain::parse_terrain_yaml(text, "<fuzz>");
    // A HyQ foot (2 cm sphere) over a few points of a crawl, as the plant asks every step.
    groove::terrain::SphereContacts contacts;
    for (const Eigen::Vector3d& c_W : {Eigen::Vector3d(0.0, 0.0, 0.02), Eigen::Vector3d(0.4, 0.2, 0.0),
                                      Eigen::Vector3d(1.5, -0.3, 0.3)}) {
      terrain.contacts(c_W, 0.02, contacts);
      (void)terrain.touchdown_lift_m(c_W, 0.02);
    }
  } catch (const YAML::Exception& error) {
    std::fprintf(stderr, "terrain_fuzzer: yaml-cpp exception escaped parse_terrain_yaml: %s\n", error.what());
    std::abort();
  } catch (const std::runtime_error&) {
  }
  return 0;
}

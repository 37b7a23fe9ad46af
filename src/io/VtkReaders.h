#pragma once
// Lattice fields read back from .vti/.pvti (what writeImageData wrote, or any VTK image data with
// cell data): mapFields starts one case from another's fields.
#include "VtkWriters.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace tabletsim::io {

// Cell-centred fields of one image, each as writeImageData takes them (x fastest, components of
// a cell adjacent), in fp32.
struct ImageFields {
    ImageGrid grid;
    std::map<std::string, std::vector<float>> fields;
    std::map<std::string, int> components;
};

// Reads the named cell arrays of a .vti or .pvti. Throws tabletsim::Error naming the file when it
// cannot be read, when its cells are not cubes, or when an array is missing (with those it has).
ImageFields readImageData(const std::filesystem::path& file, const std::vector<std::string>& names);

} // namespace tabletsim::io

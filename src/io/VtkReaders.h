#pragma once
// Lattice fields read back from .vti/.pvti (what writeImageData wrote, or any VTK image data with
// cell data): mapFields starts one case from another's fields.
#include "VtkWriters.h"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tabletsim::io {

// Cell-centred fields of one image, each as writeImageData takes them (x fastest, components of
// a cell adjacent), in fp32.
struct ImageFields {
    ImageGrid grid;
    std::map<std::string, std::vector<float>> fields;
};

// Reads the named cell arrays, each with its number of components, of a .vti or .pvti (only
// those: the others are not loaded). Throws tabletsim::Error naming the file when it or a piece
// cannot be read, when its cells are not cubes, or when an array is missing (naming those it
// has) or of another shape.
ImageFields readImageData(const std::filesystem::path& file, const std::vector<std::pair<std::string, int>>& arrays);

} // namespace tabletsim::io

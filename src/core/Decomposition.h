#pragma once
// system/decompose.yaml: how many ranks and how the lattice is split among them.
#include "Dict.h"

#include <array>
#include <string>

namespace tabletsim {

struct Decomposition {
    int numberOfRanks = 1;
    std::string method = "slabs"; // slabs | blocks
    int direction = 2;            // slabs: 0 = x, 1 = y, 2 = z
    std::array<int, 3> blocks{1, 1, 1};
};

Decomposition readDecomposition(const Dict& decompose);
// An mpirun size that disagrees with the dictionary is an error naming both.
void checkRanks(const Decomposition& d, int mpiRanks, const Dict& decompose);

} // namespace tabletsim

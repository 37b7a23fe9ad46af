#include "Decomposition.h"

#include "Error.h"

namespace tabletsim {

Decomposition readDecomposition(const Dict& d) {
    Decomposition dec;
    dec.numberOfRanks = static_cast<int>(d.integer("numberOfRanks", Range::between(1, 65536)));
    dec.method = d.word("method", {"slabs", "blocks"});
    const std::string axis = d.word("direction", {"x", "y", "z"});
    dec.direction = axis == "x" ? 0 : axis == "y" ? 1 : 2;
    const auto b = d.vector("blocks", 3, Range::atLeast(1));
    for (int i = 0; i < 3; ++i) {
        if (b[i] != static_cast<int>(b[i])) d.fail("blocks", "expected whole numbers of ranks along x, y, z");
        dec.blocks[i] = static_cast<int>(b[i]);
    }
    if (dec.method == "blocks" && dec.blocks[0] * dec.blocks[1] * dec.blocks[2] != dec.numberOfRanks)
        d.fail("blocks", "the product of blocks (" + std::to_string(dec.blocks[0] * dec.blocks[1] * dec.blocks[2]) +
                             ") must equal numberOfRanks (" + std::to_string(dec.numberOfRanks) + ")");
    return dec;
}

void checkRanks(const Decomposition& dec, int mpiRanks, const Dict& d) {
    if (dec.numberOfRanks != mpiRanks)
        d.fail("numberOfRanks", "is " + std::to_string(dec.numberOfRanks) + " but the run has " +
                                    std::to_string(mpiRanks) + " MPI ranks: set numberOfRanks or mpirun -np to agree");
}

} // namespace tabletsim

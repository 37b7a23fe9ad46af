#pragma once
// Run-time choice of a compile-time kernel: the collision operator by its dictionary name,
// plus LES, PSM and forcing switches, resolved once to a function pointer.
#include "StreamCollide.h"

#include <string>
#include <vector>

namespace tabletsim::lbm {

template <class T>
using KernelFunction = void (*)(FlowField<T>&, const KernelParameters&, const SolidField&);

struct KernelChoice {
    std::string collision; // a name from collisionModels()
    bool les = false;
    bool psm = false;
    bool forced = false;
};

// Throws Error naming the valid operators for an unknown name.
template <class T>
KernelFunction<T> selectKernel(const KernelChoice& choice);

extern template KernelFunction<float> selectKernel<float>(const KernelChoice&);
extern template KernelFunction<double> selectKernel<double>(const KernelChoice&);

} // namespace tabletsim::lbm

#include "Kernels.h"

#include "FluidSettings.h"
#include "collision/Bgk.h"
#include "collision/Regularized.h"
#include "collision/Trt.h"
#include "core/Error.h"

namespace tabletsim::lbm {

namespace {

template <class T, class Op>
KernelFunction<T> withSwitches(const KernelChoice& c) {
    // 8 instantiations per operator and precision; each is the whole loop, specialised.
    if (c.les) {
        if (c.psm) return c.forced ? &streamCollide<T, Op, true, true, true> : &streamCollide<T, Op, true, true, false>;
        return c.forced ? &streamCollide<T, Op, true, false, true> : &streamCollide<T, Op, true, false, false>;
    }
    if (c.psm) return c.forced ? &streamCollide<T, Op, false, true, true> : &streamCollide<T, Op, false, true, false>;
    return c.forced ? &streamCollide<T, Op, false, false, true> : &streamCollide<T, Op, false, false, false>;
}

} // namespace

template <class T>
KernelFunction<T> selectKernel(const KernelChoice& c) {
    // A new operator is one header in collision/ and one line here (and in collisionModels()).
    if (c.collision == Bgk::name) return withSwitches<T, Bgk>(c);
    if (c.collision == Trt::name) return withSwitches<T, Trt>(c);
    if (c.collision == Regularized::name) return withSwitches<T, Regularized>(c);
    std::string valid;
    for (const auto& m : collisionModels()) valid += (valid.empty() ? "" : ", ") + m;
    throw Error("unknown collision operator '" + c.collision + "'; valid: " + valid);
}

template KernelFunction<float> selectKernel<float>(const KernelChoice&);
template KernelFunction<double> selectKernel<double>(const KernelChoice&);

} // namespace tabletsim::lbm

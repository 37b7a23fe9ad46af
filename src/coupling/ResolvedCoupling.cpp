#include "ResolvedCoupling.h"

#include <cmath>

namespace tabletsim::coupling {

double LatticeFrame::force() const { return density * std::pow(dx, 4) / (dt * dt); }

ResolvedCoupling::ResolvedCoupling(const LatticeFrame& frame, std::array<int, 3> n, std::array<bool, 3> periodic)
    : frame_(frame), overlay_(n, periodic) {}

void ResolvedCoupling::attach(dem::Liggghts& lig, const std::array<double, 3>& gravity) {
    loads_.attach(lig);
    loads_.setBuoyancy(frame_.density, gravity);
}

template <class T>
void ResolvedCoupling::step(dem::Liggghts& lig, const lbm::FlowField<T>& f, std::vector<float>& fraction,
                            std::vector<std::uint8_t>& flags, const lbm::SolidField& base,
                            const lbm::KernelParameters& p, const std::function<void(const lbm::SolidField&)>& fluidStep,
                            long long demSteps) {
    particles_ = lig.gatherAll();
    const std::size_t n = particles_.size();
    std::vector<Particle> lattice(n);
    for (std::size_t i = 0; i < n; ++i) {
        Particle& q = lattice[i];
        for (int a = 0; a < 3; ++a) {
            q.centre[a] = (particles_.x[3 * i + a] - frame_.origin[a]) / frame_.dx;
            q.velocity[a] = particles_.v[3 * i + a] * frame_.dt / frame_.dx;
            q.spin[a] = particles_.omega[3 * i + a] * frame_.dt;
        }
        q.radius = particles_.radius[i] / frame_.dx;
    }
    overlay_.apply(lattice, fraction, flags, base.spin);
    const lbm::SolidField solid = overlay_.solid(base);
    const std::vector<ParticleLoad> loads = overlay_.loads(f, solid, p);
    fluidStep(solid);
    overlay_.remove(fraction, flags);
    forces_.resize(n);
    torques_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a) {
            forces_[i][a] = loads[i].force[a] * frame_.force();
            torques_[i][a] = loads[i].torque[a] * frame_.torque();
        }
    if (internalInertia_)
        inner_.correct(particles_, frame_.density, frame_.dt, forces_, torques_);
    loads_.set(particles_.tag, forces_, torques_);
    lig.run(demSteps);
}

template void ResolvedCoupling::step<float>(dem::Liggghts&, const lbm::FlowField<float>&, std::vector<float>&,
                                            std::vector<std::uint8_t>&, const lbm::SolidField&,
                                            const lbm::KernelParameters&,
                                            const std::function<void(const lbm::SolidField&)>&, long long);
template void ResolvedCoupling::step<double>(dem::Liggghts&, const lbm::FlowField<double>&, std::vector<float>&,
                                             std::vector<std::uint8_t>&, const lbm::SolidField&,
                                             const lbm::KernelParameters&,
                                             const std::function<void(const lbm::SolidField&)>&, long long);

} // namespace tabletsim::coupling

#include "ParticleContacts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace tabletsim::dem {

std::vector<std::pair<std::size_t, std::size_t>> touchingPairs(const Particles& p) {
    const std::size_t n = p.size();
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    if (n == 0) return pairs;
    const double cell = 2.0 * *std::max_element(p.radius.begin(), p.radius.end());
    double lo[3] = {1e300, 1e300, 1e300};
    for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p.x[3 * i + d]);
    const auto key = [&](std::size_t i) {
        std::array<long long, 3> k;
        for (int d = 0; d < 3; ++d) k[d] = static_cast<long long>(std::floor((p.x[3 * i + d] - lo[d]) / cell));
        return k;
    };
    std::map<std::array<long long, 3>, std::vector<std::size_t>> grid;
    for (std::size_t i = 0; i < n; ++i) grid[key(i)].push_back(i);
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = key(i);
        for (long long a = -1; a <= 1; ++a)
            for (long long b = -1; b <= 1; ++b)
                for (long long c = -1; c <= 1; ++c) {
                    const auto it = grid.find({k[0] + a, k[1] + b, k[2] + c});
                    if (it == grid.end()) continue;
                    for (std::size_t j : it->second) {
                        if (j <= i) continue;
                        double d2 = 0;
                        for (int d = 0; d < 3; ++d) d2 += std::pow(p.x[3 * i + d] - p.x[3 * j + d], 2);
                        const double rs = p.radius[i] + p.radius[j];
                        if (d2 < rs * rs) pairs.emplace_back(i, j);
                    }
                }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

std::vector<std::int32_t> coordination(const Particles& p) {
    std::vector<std::int32_t> z(p.size(), 0);
    for (const auto& [i, j] : touchingPairs(p)) {
        ++z[i];
        ++z[j];
    }
    return z;
}

} // namespace tabletsim::dem

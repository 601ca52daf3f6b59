#include "core/math/noise/gyro_noise_blocks.h"
#include "core/math/noise/noise_processes.h"
#include "core/math/noise/random.h"
#include "core/math/parallel_for.h"
#include "core/math/units.h"

#include <algorithm>
#include <cmath>

namespace northseek::noise {

namespace {

// The ziggurat of 128 layers for the standard normal (Marsaglia and Tsang, J. Stat. Softw. 5(8), 2000), in
// the form of Doornik, "An Improved Ziggurat Method to Generate Normal Random Samples" (2005): R is the
// start of the tail, V the area of each layer.
struct Ziggurat {
    static constexpr int kLayers = 128;
    static constexpr double kR = 3.442619855899;
    static constexpr double kV = 9.91256303526217e-3;
    double x[kLayers + 1];
    double ratio[kLayers];
    Ziggurat() {
        double f = std::exp(-0.5 * kR * kR);
        x[0] = kV / f; // the bottom layer: the base rectangle plus the tail
        x[1] = kR;
        x[kLayers] = 0.0;
        for (int i = 2; i < kLayers; ++i) {
            x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + f));
            f = std::exp(-0.5 * x[i] * x[i]);
        }
        for (int i = 0; i < kLayers; ++i)
            ratio[i] = x[i + 1] / x[i];
    }
};

const Ziggurat& ziggurat() {
    static const Ziggurat z;
    return z;
}

// xoshiro256** (Blackman and Vigna, "Scrambled linear pseudorandom number generators", 2021): 256 bits of
// state, period 2^256 - 1, a few cycles a draw; seeded by SplitMix64 as its authors advise. The twister's
// refills were a sixth of a simulation's time.
class Xoshiro256 {
public:
    explicit Xoshiro256(std::uint64_t seed) {
        for (std::uint64_t& w : s_)
            w = splitMix64(seed);
    }
    std::uint64_t operator()() {
        const std::uint64_t out = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return out;
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
};

// Uniform in (0, 1): never 0, so that its log is finite.
inline double open01(Xoshiro256& g) {
    return (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
}

inline double normal(Xoshiro256& g, const Ziggurat& z) {
    for (;;) {
        const std::uint64_t bits = g();
        // The top 53 bits give u in [-1, 1), the low 7 the layer: disjoint bits of one draw.
        const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;
        const int i = static_cast<int>(bits & 0x7F);
        if (std::fabs(u) < z.ratio[i]) // inside the layer's rectangle: 98.8 % of draws
            return u * z.x[i];
        if (i == 0) { // the tail beyond R (Marsaglia 1964)
            double a, b;
            do {
                a = std::log(open01(g)) / Ziggurat::kR;
                b = std::log(open01(g));
            } while (-2.0 * b < a * a);
            return u < 0.0 ? a - Ziggurat::kR : Ziggurat::kR - a;
        }
        const double xx = u * z.x[i]; // in the wedge: accept under the density
        const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - xx * xx));
        const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - xx * xx));
        if (f1 + open01(g) * (f0 - f1) < 1.0)
            return xx;
    }
}

// One generator per (term, block): a block's numbers depend on the seed and its index only.
enum Term : std::uint64_t {
    Initial = 0,
    White = 1,
    Walk = 2,
    Popcorn = 3,
    Quantization = 4,
    FirstMember = 16
};

Xoshiro256 engine(std::uint64_t seed, std::uint64_t term, std::uint64_t block) {
    std::uint64_t s = seed ^ (term * 0xD1B54A32D192ED03ull) ^ (block * 0x8CB92BA72F3D8DD7ull);
    return Xoshiro256(splitMix64(s));
}

} // namespace

GyroNoiseBlocks::GyroNoiseBlocks(const SensorSpec& spec, double dt_s, std::uint64_t seed, unsigned threads)
    : dt_(dt_s > 0.0 && std::isfinite(dt_s) ? dt_s : 1.0 / 100.0), seed_(seed),
      threads_(threads > 0 ? threads : hardwareThreads()) {
    // The parameters exactly as GyroModel turns the spec into its processes.
    whiteSigma_ = units::degPerSqrtHToDegPerSqrtS(spec.noise.arw_deg_per_sqrt_h) / std::sqrt(dt_);
    walkStep_ = units::degPerHPerSqrtHToDegPerSPerSqrtS(spec.noise.rrw_deg_per_h_per_sqrt_h) * std::sqrt(dt_);
    const double floor =
        biasInstabilityFloorFactor * units::degPerHToDegPerS(spec.noise.bias_instability_deg_per_h);
    if (floor > 0.0) {
        const FlickerBankDesign d = designFlickerBank(floor, spec.flicker_tau_min_s, spec.flicker_tau_max_s);
        for (double tau : d.tauC) {
            Member m;
            m.sigma = d.sigma;
            m.phi = std::exp(-dt_ / tau);
            m.gain = d.sigma * std::sqrt(std::max(0.0, 1.0 - m.phi * m.phi));
            members_.push_back(m);
        }
    }
    if (spec.popcorn_step_dps != 0.0 && spec.popcorn_rate_hz > 0.0) {
        popcornHalf_ = 0.5 * spec.popcorn_step_dps;
        popcornFlip_ = 0.5 * (1.0 - std::exp(-2.0 * spec.popcorn_rate_hz * dt_));
    }
    quantAmp_ = spec.noise.quantization_deg * std::sqrt(12.0);
    // phi^(j+1) for the inherited state, down to where it no longer moves a double of the sum (and before
    // it would become a slow subnormal).
    for (const Member& m : members_) {
        std::vector<double> p;
        for (double v = m.phi; p.size() < kBlock && v > 1e-200; v *= m.phi)
            p.push_back(v);
        pow_.push_back(std::move(p));
    }
    // The state before sample 0: the stationary distribution of each process (the walk starts at 0).
    Xoshiro256 g = engine(seed_, Initial, 0);
    const Ziggurat& z = ziggurat();
    for (const Member& m : members_)
        memberState_.push_back(m.sigma * normal(g, z));
    popcornSign_ = open01(g) < 0.5 ? -1.0 : 1.0;
    quantLast_ = quantAmp_ * (open01(g) - 0.5);
}

void GyroNoiseBlocks::generate(Block& b, std::uint64_t index) const {
    const Ziggurat& z = ziggurat();
    const std::size_t n = kBlock;
    b.local.assign(n, 0.0);
    double* const out = b.local.data();
    if (whiteSigma_ > 0.0) {
        Xoshiro256 g = engine(seed_, White, index);
        for (std::size_t j = 0; j < n; ++j)
            out[j] = whiteSigma_ * normal(g, z);
    }
    b.memberEnd.assign(members_.size(), 0.0);
    std::size_t m = 0;
    // Two members at a time: their generators and recursions are independent, so the core overlaps them
    // (the bank is ~20 members, most of a simulation's time); each member draws the same numbers as alone and
    // out[j] adds them in the same order, so the block is bit for bit the one-at-a-time block.
    for (; m + 1 < members_.size(); m += 2) {
        Xoshiro256 g0 = engine(seed_, FirstMember + m, index);
        Xoshiro256 g1 = engine(seed_, FirstMember + m + 1, index);
        const double phi0 = members_[m].phi, gain0 = members_[m].gain;
        const double phi1 = members_[m + 1].phi, gain1 = members_[m + 1].gain;
        double x0 = 0.0, x1 = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            x0 = phi0 * x0 + gain0 * normal(g0, z);
            x1 = phi1 * x1 + gain1 * normal(g1, z);
            out[j] = (out[j] + x0) + x1;
        }
        b.memberEnd[m] = x0;
        b.memberEnd[m + 1] = x1;
    }
    for (; m < members_.size(); ++m) {
        Xoshiro256 g = engine(seed_, FirstMember + m, index);
        const double phi = members_[m].phi, gain = members_[m].gain;
        double x = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            x = phi * x + gain * normal(g, z);
            out[j] += x;
        }
        b.memberEnd[m] = x;
    }
    b.walkEnd = 0.0;
    if (walkStep_ > 0.0) {
        Xoshiro256 g = engine(seed_, Walk, index);
        double w = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
            w += walkStep_ * normal(g, z);
            out[j] += w;
        }
        b.walkEnd = w;
    }
    b.parityEnd = 1;
    if (popcornHalf_ != 0.0) {
        // Over dt the state flips an odd number of times with probability (1 - exp(-2 lambda dt)) / 2.
        Xoshiro256 g = engine(seed_, Popcorn, index);
        b.parity.resize(n);
        signed char p = 1;
        for (std::size_t j = 0; j < n; ++j) {
            if (open01(g) < popcornFlip_)
                p = static_cast<signed char>(-p);
            b.parity[j] = p;
        }
        b.parityEnd = p;
    }
    if (quantAmp_ > 0.0) {
        // White in angle with rms Q: the rate error is the difference of two uniform angle errors over dt.
        Xoshiro256 g = engine(seed_, Quantization, index);
        double prev = quantAmp_ * (open01(g) - 0.5);
        b.quantFirst = prev;
        for (std::size_t j = 1; j < n; ++j) {
            const double e = quantAmp_ * (open01(g) - 0.5);
            out[j] += (e - prev) / dt_;
            prev = e;
        }
        b.quantLast = prev;
    }
}

void GyroNoiseBlocks::refill() {
    const std::size_t count = std::max<std::size_t>(2, 2 * static_cast<std::size_t>(threads_));
    round_.resize(count);
    parallelFor(count, threads_, [&](std::size_t i) { generate(round_[i], nextBlock_ + i); });
    nextBlock_ += count;
    // What each block inherits, in order (a few numbers per block), then the additions on all threads.
    struct Entering {
        std::vector<double> members;
        double walk = 0.0, sign = 1.0, quant = 0.0;
    };
    std::vector<Entering> in(count);
    for (std::size_t i = 0; i < count; ++i) {
        const Block& b = round_[i];
        in[i] = Entering{memberState_, walkState_, popcornSign_, quantLast_};
        for (std::size_t m = 0; m < members_.size(); ++m) {
            const double phiN = pow_[m].size() == kBlock ? pow_[m].back() : 0.0;
            memberState_[m] = b.memberEnd[m] + phiN * memberState_[m];
        }
        walkState_ += b.walkEnd;
        popcornSign_ *= static_cast<double>(b.parityEnd);
        if (quantAmp_ > 0.0)
            quantLast_ = b.quantLast;
    }
    ready_.resize(count * kBlock);
    parallelFor(count, threads_, [&](std::size_t i) {
        const Block& b = round_[i];
        const Entering& e = in[i];
        double* const out = ready_.data() + i * kBlock;
        for (std::size_t j = 0; j < kBlock; ++j)
            out[j] = b.local[j] + e.walk;
        if (popcornHalf_ != 0.0)
            for (std::size_t j = 0; j < kBlock; ++j)
                out[j] += popcornHalf_ * e.sign * static_cast<double>(b.parity[j]);
        if (quantAmp_ > 0.0)
            out[0] += (b.quantFirst - e.quant) / dt_;
        for (std::size_t m = 0; m < members_.size(); ++m) {
            const double x = e.members[m];
            const std::vector<double>& p = pow_[m];
            for (std::size_t j = 0; j < p.size(); ++j)
                out[j] += p[j] * x;
        }
    });
    pos_ = 0;
}

} // namespace northseek::noise

// libFuzzer target: the plan reader (experiment::parsePlan on arbitrary JSON bytes). Whatever the bytes, it
// must not crash or hang, must refuse with one line, and a plan it accepts must survive planToJson/parsePlan
// unchanged in the fields its scheme uses (the round trip plan.h promises), with finite durations.
#include "core/experiment/plan.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace {

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "fuzz_plan: %s\n", what);
    __builtin_trap();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace northseek::experiment;
    const PlanResult r =
        parsePlan(QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)));
    if (!r) {
        if (r.error.isEmpty() || r.error.contains(QLatin1Char('\n')))
            broken("a refusal without exactly one line of message");
        return 0;
    }
    const Plan& p = *r.plan;
    for (double v :
         {p.dwell_s, p.settle_s, p.rate_dps, p.revolutions, p.duration_s, p.warmup_s, p.target_sigma_deg})
        if (!std::isfinite(v))
            broken("an accepted plan with a non-finite number");
    for (double a : p.positions_deg)
        if (!std::isfinite(a))
            broken("an accepted plan with a non-finite angle");
    const PlanResult again = parsePlan(planToJson(p));
    if (!again)
        broken("planToJson of an accepted plan is refused");
    const Plan& q = *again.plan;
    // planToJson writes only the fields the plan's scheme uses (a positions plan keeps a rate_dps it was
    // given, but nothing reads it), so the round trip is compared on those.
    bool same = q.name == p.name && q.description == p.description && q.scheme == p.scheme &&
                q.positions_deg == p.positions_deg && q.settle_s == p.settle_s && q.warmup_s == p.warmup_s &&
                q.target_sigma_deg == p.target_sigma_deg && q.settle_detect == p.settle_detect;
    switch (p.scheme) {
    case Scheme::Positions:
        same = same && q.dwell_s == p.dwell_s && q.sweeps == p.sweeps && q.order == p.order;
        break;
    case Scheme::Continuous:
        same = same && q.rate_dps == p.rate_dps && q.revolutions == p.revolutions;
        break;
    case Scheme::Static:
        same = same && q.duration_s == p.duration_s;
        break;
    }
    if (!same)
        broken("parsePlan(planToJson(p)) != p");
    return 0;
}

// Guarded motions: any motion primitive with `max_force` stops where the force from outside on
// the hand passes it (docs/dsl.md, arm_move's guards, also arm_rotate's and arm_move_periodic's).

#include <gtest/gtest.h>

#include "fake_drivers.hpp"
#include "standard_primitives.hpp"

namespace lam {
namespace {

using Context = test::BareContext;

PrimitiveCall call(std::string name, std::vector<std::pair<std::string, Value>> args) {
  PrimitiveCall c;
  c.name = std::move(name);
  for (auto& [k, v] : args) c.args.push_back({k, std::move(v)});
  return c;
}

/// Ticks until the primitive ends; the number of ticks, or -1 when it runs past `limit`.
int ticks_until_done(Primitive& p, Context& ctx, int limit, int push_at) {
  for (int k = 0; k < limit; ++k) {
    if (k == push_at) ctx.arm_.force = Eigen::Vector3d(0, 0, 6.0);
    if (p.tick(ctx, 0.001).kind != PrimitiveStatus::Kind::running) return k;
  }
  return -1;
}

TEST(Guards, ARotationAndAPeriodicMotionStopWhereThePushPassesTheirMaximum) {
  const Value limit{Quantity{5.0, Dimension::force}};
  for (const bool guarded : {false, true}) {
    Context ctx;
    auto rotate = primitives::make("arm_rotate");
    auto args = std::vector<std::pair<std::string, Value>>{{"axis", Value{Vector{{Quantity{0}, Quantity{1}, Quantity{0}}}}},
                                                            {"angle", Value{Quantity{1.0, Dimension::angle}}},
                                                            {"duration", Value{Quantity{2.0, Dimension::time}}}};
    if (guarded) args.emplace_back("max_force", limit);
    rotate->start(call("arm_rotate", args), ctx);
    const int rotated = ticks_until_done(*rotate, ctx, 10000, 300);
    if (guarded) EXPECT_EQ(rotated, 300);
    else EXPECT_GT(rotated, 2000);  // the whole 2 s and its settling

    Context ctx2;
    auto saw = primitives::make("arm_move_periodic");
    auto pargs = std::vector<std::pair<std::string, Value>>{{"a", Value{Vector{{Quantity{0.01}, Quantity{0}, Quantity{0}}}}},
                                                             {"omega", Value{Quantity{2.0, Dimension::angular_velocity}}},
                                                             {"duration", Value{Quantity{1.0, Dimension::time}}}};
    if (guarded) pargs.emplace_back("max_force", limit);
    saw->start(call("arm_move_periodic", pargs), ctx2);
    const int sawn = ticks_until_done(*saw, ctx2, 10000, 200);
    if (guarded) EXPECT_EQ(sawn, 200);
    else EXPECT_GE(sawn, 999);
  }
}

}  // namespace
}  // namespace lam

// Times Pinocchio's algorithms the way `urdyn bench` times urdyn's, so the two can be compared
// in one run: 64 random states, a warm-up, batches of ~10 ms, median and min ns per call.
// Built by benches/compare_pinocchio.py against the pip-installed Pinocchio (and Debian's
// Eigen), -O3 -DNDEBUG. Prints one JSON object in `urdyn bench --json`'s shape.
//
//   pinocchio_bench ROBOT.urdf [batches] [batch_ms] [fixed|floating] [KEY,KEY,...|all] [calls]
//                   [FRAME OTHER_FRAME [CONTACT,CONTACT,...]]
//
// With `calls` >= 0, each selected key is called exactly that many times, untimed (for
// instruction counts under callgrind, as `urdyn bench --calls`); -1 times them. FRAME and
// OTHER_FRAME are the link frames of `jacobian` and `jacobian_alternating`, as `urdyn bench
// --json` reports them in "frames" (default: the child links of the last and the middle joint).
// CONTACTS are the link frames of `constrained_aba`'s 3-D LOCAL point contacts, as `urdyn bench
// --json` reports them in "contact_frames".
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/centroidal.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea-second-order-derivatives.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/constrained-dynamics.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "timing.hpp"

using namespace pinocchio;

int main(int argc, char** argv) {
  if (argc < 2) { std::fprintf(stderr, "usage: %s ROBOT.urdf [batches] [batch_ms] [fixed|floating] [KEY,...|all] [calls]\n", argv[0]); return 2; }
  int batches = argc > 2 ? std::atoi(argv[2]) : 30;
  double batch_ms = argc > 3 ? std::atof(argv[3]) : 10.0;
  bool floating = argc > 4 && std::string(argv[4]) == "floating";
  std::string keys = argc > 5 ? std::string(",") + argv[5] + "," : ",all,";
  long calls = argc > 6 ? std::atol(argv[6]) : -1;
  Model model;
  if (floating)
    pinocchio::urdf::buildModel(argv[1], JointModelFreeFlyer(), model);
  else
    pinocchio::urdf::buildModel(argv[1], model);
  Data data(model);
  std::srand(1);
  std::vector<Eigen::VectorXd> qs, vs, as, taus;
  for (int k = 0; k < 64; ++k) {
    qs.push_back(randomConfiguration(model, -M_PI * Eigen::VectorXd::Ones(model.nq), M_PI * Eigen::VectorXd::Ones(model.nq)));
    vs.push_back(Eigen::VectorXd::Random(model.nv));
    as.push_back(Eigen::VectorXd::Random(model.nv));
    taus.push_back(rnea(model, data, qs.back(), vs.back(), as.back()));
  }
  auto child_link = [&](JointIndex j) {
    for (FrameIndex f = 0; f < (FrameIndex)model.nframes; ++f)
      if (model.frames[f].type == BODY && model.frames[f].parentJoint == j) return f;
    return (FrameIndex)0;
  };
  FrameIndex frame = argc > 7 ? model.getFrameId(argv[7], BODY) : child_link(model.njoints - 1);
  FrameIndex other = argc > 8 ? model.getFrameId(argv[8], BODY) : child_link(std::max(1, (int)model.njoints / 2));
  if (frame >= (FrameIndex)model.nframes || other >= (FrameIndex)model.nframes) {
    std::fprintf(stderr, "unknown frame %s or %s\n", argc > 7 ? argv[7] : "", argc > 8 ? argv[8] : "");
    return 2;
  }
  Data::Matrix6x J(6, model.nv);
  std::vector<std::pair<std::string, std::pair<double, double>>> r;
  auto bench = [&](const char* key, auto&& f) {
    if (keys != ",all," && keys.find(std::string(",") + key + ",") == std::string::npos) return;
    if (calls >= 0) {
      for (long k = 0; k < calls; ++k) { f(k % 64); asm volatile("" : : : "memory"); }
      r.push_back({key, {0.0, 0.0}});
    } else {
      r.push_back({key, time_it(f, batches, batch_ms)});
    }
  };
  bench("fk", [&](int k) { forwardKinematics(model, data, qs[k]); });
  // computeFrameJacobian runs FK of the frame's support path and writes its columns; J is
  // cleared every call (the columns off the path must be zero).
  bench("jacobian", [&](int k) { J.setZero(); computeFrameJacobian(model, data, qs[k], frame, LOCAL_WORLD_ALIGNED, J); });
  bench("jacobian_alternating", [&](int k) { J.setZero(); computeFrameJacobian(model, data, qs[k], k % 2 == 0 ? frame : other, LOCAL_WORLD_ALIGNED, J); });
  bench("rnea", [&](int k) { rnea(model, data, qs[k], vs[k], as[k]); });
  bench("crba", [&](int k) { crba(model, data, qs[k], Convention::WORLD); data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>(); });
  bench("gravity", [&](int k) { computeGeneralizedGravity(model, data, qs[k]); });
  bench("nle", [&](int k) { nonLinearEffects(model, data, qs[k], vs[k]); });
  bench("coriolis", [&](int k) { computeCoriolisMatrix(model, data, qs[k], vs[k]); });
  // The faster of the two conventions (LOCAL when counting: the faster one on every robot here).
  bench("aba", [&](int k) { aba(model, data, qs[k], vs[k], taus[k], Convention::LOCAL); });
  if (calls < 0 && !r.empty() && r.back().first == "aba") {
    auto local = r.back().second;
    r.pop_back();
    bench("aba", [&](int k) { aba(model, data, qs[k], vs[k], taus[k], Convention::WORLD); });
    if (local.first < r.back().second.first) r.back().second = local;
  }
  // One call gives dtau/dq, dtau/dqd, tau and the upper triangle of M: `rnea_derivatives` (urdyn:
  // the two derivatives) and `rnea_derivatives_full` (urdyn: those, tau and the full M).
  bench("rnea_derivatives", [&](int k) { computeRNEADerivatives(model, data, qs[k], vs[k], as[k]); });
  bench("rnea_derivatives_full", [&](int k) { computeRNEADerivatives(model, data, qs[k], vs[k], as[k]); });
  bench("aba_derivatives", [&](int k) { computeABADerivatives(model, data, qs[k], vs[k], taus[k]); });
  // Full symmetric M⁻¹ as urdyn returns it (Pinocchio fills the upper triangle).
  bench("minv", [&](int k) { computeMinverse(model, data, qs[k]); data.Minv.triangularView<Eigen::StrictlyLower>() = data.Minv.transpose().triangularView<Eigen::StrictlyLower>(); });
  // computeSubtreeComs = false: the whole robot's COM only, as urdyn's key computes.
  bench("com", [&](int k) { centerOfMass(model, data, qs[k], false); });
  bench("jacobian_com", [&](int k) { jacobianCenterOfMass(model, data, qs[k], false); });
  bench("ccrba", [&](int k) { ccrba(model, data, qs[k], vs[k]); });
  // The joint-torque regressor Y (data.jointTorqueRegressor), as urdyn's `regressor`.
  bench("regressor", [&](int k) { computeJointTorqueRegressor(model, data, qs[k], vs[k], as[k]); });
  // The four nv³ tensors (d2tau/dq2, d2tau/dv2, d2tau/dqdv, dtau/dadq), as urdyn's
  // `rnea_second_order`.
  Eigen::Tensor<double, 3> t1(model.nv, model.nv, model.nv), t2(model.nv, model.nv, model.nv),
      t3(model.nv, model.nv, model.nv), t4(model.nv, model.nv, model.nv);
  bench("rnea_second_order", [&](int k) {
    t1.setZero(); t2.setZero(); t3.setZero(); t4.setZero();
    ComputeRNEASecondOrderDerivatives(model, data, qs[k], vs[k], as[k], t1, t2, t3, t4);
  });
  // Constrained forward dynamics: constraintDynamics with 3-D LOCAL point contacts on the
  // frames urdyn's `constrained_aba` uses (initConstraintDynamics once, outside the timing).
  if (argc > 9) {
    std::vector<RigidConstraintModel> cms;
    std::string list = argv[9];
    for (size_t start = 0; start <= list.size();) {
      size_t end = list.find(',', start);
      if (end == std::string::npos) end = list.size();
      std::string name = list.substr(start, end - start);
      start = end + 1;
      if (name.empty()) continue;
      FrameIndex f = model.getFrameId(name, BODY);
      if (f >= (FrameIndex)model.nframes) { std::fprintf(stderr, "unknown contact frame %s\n", name.c_str()); return 2; }
      cms.emplace_back(CONTACT_3D, model, model.frames[f].parentJoint, model.frames[f].placement, LOCAL);
    }
    std::vector<RigidConstraintData> cds;
    for (auto& c : cms) cds.emplace_back(c);
    initConstraintDynamics(model, data, cms, cds);
    ProximalSettings prox(1e-12, 0.0, 1);
    bench("constrained_aba", [&](int k) { constraintDynamics(model, data, qs[k], vs[k], taus[k], cms, cds, prox); });
  }
  std::printf("{\"robot\": \"%s\", \"nv\": %d, \"frames\": [\"%s\", \"%s\"], \"results\": {", model.name.c_str(), model.nv,
              model.frames[frame].name.c_str(), model.frames[other].name.c_str());
  for (size_t i = 0; i < r.size(); ++i)
    std::printf("%s\"%s\": {\"median_ns\": %.1f, \"min_ns\": %.1f}", i ? ", " : "", r[i].first.c_str(), r[i].second.first, r[i].second.second);
  std::printf("}}\n");
  return 0;
}

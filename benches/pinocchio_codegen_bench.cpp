// Code-generated Pinocchio (CppADCodeGen, `pinocchio/codegen/cppadcg-algo.hpp`) against the C
// that `urdyn codegen --lang c` writes for the same robot, in one process, alternating.
// Built and driven by benches/codegen_bench.py; both sides are shared libraries compiled by
// the same gcc with the same flags (FLAGS, e.g. "-O3"; CppADCodeGen adds -fPIC, the script
// compiles urdyn's file with -fPIC -shared).
//
//   pinocchio_codegen_bench ROBOT.urdf URDYN.so PREFIX WORKDIR FLAGS KEYS [rounds] [batch_ms]
//   pinocchio_codegen_bench ... FLAGS KEY --calls N pinocchio|urdyn
//
// KEYS: comma-separated, of rnea, crba, aba, minv, rnea_derivatives, aba_derivatives.
// WORKDIR holds CppADCodeGen's libraries (cg_<key>_eval_<model>.so), reused when present (the
// script names WORKDIR after the flags). Prints one JSON object: per key the best median ns per
// call of Pinocchio's `evalFunction` (what a user of the class calls: copies in, the generated
// function through CppADCodeGen's model interface, copies out into Eigen matrices), of the
// generated function alone (`ForwardZero` on the input and output arrays), of urdyn's function,
// the time to generate and compile the Pinocchio library, and the largest relative difference
// of the two sides' outputs at 64 states (the harness exits 1 above 1e-9: the two must compute
// the same numbers to be compared).
//
// With --calls, only KEY of one side is set up and called N times inside `measured_calls`, for
// `valgrind --tool=callgrind --toggle-collect=measured_calls` (instructions per call).
#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <pinocchio/codegen/cppadcg-algo.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "timing.hpp"

using namespace pinocchio;
typedef Eigen::VectorXd Vec;
typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> RowMat;

// Access to the generated function behind Pinocchio's classes (a protected member there).
template <class G> struct Exposed : G {
  using G::G;
  void raw(const Vec& x, Vec& y) {
    CppAD::cg::ArrayView<const double> xv(x.data(), (size_t)x.size());
    CppAD::cg::ArrayView<double> yv(y.data(), (size_t)y.size());
    this->generatedFun_ptr->ForwardZero(xv, yv);
  }
};

extern "C" __attribute__((noinline)) void measured_calls(const std::function<void(int)>& f, long n) {
  for (long k = 0; k < n; ++k) {
    f(k % 64);
    asm volatile("" : : : "memory");
  }
}

static double rel_diff(const double* a, const double* b, long n) {
  double scale = 1.0, d = 0.0;
  for (long i = 0; i < n; ++i) scale = std::max(scale, std::fabs(b[i]));
  for (long i = 0; i < n; ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d / scale;
}

// One algorithm on both sides: `pin(k)` / `pin_raw(k)` / `ours(k)` run state k; after a call,
// `pin_out` / `our_out` give the outputs both compute, in one layout, for the comparison.
struct Case {
  std::function<void(int)> pin, pin_raw, ours;
  std::function<std::vector<double>()> pin_out, our_out;
  double generate_s = 0.0;
};

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: %s ROBOT.urdf URDYN.so PREFIX WORKDIR FLAGS KEYS [rounds] [batch_ms] | KEY --calls N pinocchio|urdyn\n", argv[0]);
    return 2;
  }
  std::string urdf = argv[1], prefix = argv[3], workdir = argv[4], flags = argv[5];
  std::string keys = std::string(",") + argv[6] + ",";
  bool counting = argc > 7 && std::string(argv[7]) == "--calls";
  long calls = counting && argc > 9 ? std::atol(argv[8]) : 0;
  std::string side = counting && argc > 9 ? argv[9] : "";
  int rounds = !counting && argc > 7 ? std::atoi(argv[7]) : 3;
  double batch_ms = !counting && argc > 8 ? std::atof(argv[8]) : 10.0;
  if (counting && side != "pinocchio" && side != "urdyn") { std::fprintf(stderr, "--calls N pinocchio|urdyn\n"); return 2; }

  Model model;
  pinocchio::urdf::buildModel(urdf, model);
  const long nq = model.nq, nv = model.nv;
  void* so = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
  if (!so) { std::fprintf(stderr, "%s\n", dlerror()); return 2; }
  auto sym = [&](const char* name) {
    void* p = dlsym(so, (prefix + "_" + name).c_str());
    if (!p) { std::fprintf(stderr, "no %s_%s in %s\n", prefix.c_str(), name, argv[2]); std::exit(2); }
    return p;
  };
  if (chdir(workdir.c_str()) != 0) { std::perror(workdir.c_str()); return 2; }

  std::srand(1);
  std::vector<Vec> qs, vs, as, taus;
  for (int k = 0; k < 64; ++k) {
    qs.push_back(randomConfiguration(model, -M_PI * Vec::Ones(nq), M_PI * Vec::Ones(nq)));
    vs.push_back(Vec::Random(nv));
    as.push_back(Vec::Random(nv));
    taus.push_back(Vec::Random(nv) * 10.0);
  }
  auto wanted = [&](const char* key) {
    return keys.find(std::string(",") + key + ",") != std::string::npos;
  };
  // Generates and compiles (or loads from WORKDIR) Pinocchio's library for `g`, timing it.
  auto prepare = [&](auto& g, Case& c) {
    auto s = std::chrono::steady_clock::now();
    g.initLib();
    if (!g.existLib()) g.compileLib("/usr/bin/gcc", flags);
    g.loadLib(false);
    c.generate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s).count();
  };
  auto upper = [nv](const double* full, bool row_major) {
    std::vector<double> u;
    for (long i = 0; i < nv; ++i)
      for (long j = i; j < nv; ++j) u.push_back(row_major ? full[i * nv + j] : full[j * nv + i]);
    return u;
  };
  auto cat = [](std::initializer_list<const RowMat*> ms) {
    std::vector<double> v;
    for (auto m : ms) v.insert(v.end(), m->data(), m->data() + m->size());
    return v;
  };
  bool set_up_pin = !counting || side == "pinocchio";
  std::map<std::string, Case> cases;
  std::vector<std::string> order;

  // Buffers of urdyn's side.
  Vec tau(nv), qdd(nv);
  RowMat M(nv, nv), Minv(nv, nv), d1(nv, nv), d2(nv, nv), d3(nv, nv);
  Vec x(nq + 2 * nv), xq(nq), y;

  std::unique_ptr<Exposed<CodeGenRNEA<double>>> g_rnea;
  std::unique_ptr<Exposed<CodeGenCRBA<double>>> g_crba;
  std::unique_ptr<Exposed<CodeGenABA<double>>> g_aba;
  std::unique_ptr<Exposed<CodeGenMinv<double>>> g_minv;
  std::unique_ptr<Exposed<CodeGenRNEADerivatives<double>>> g_drnea;
  std::unique_ptr<Exposed<CodeGenABADerivatives<double>>> g_daba;
  Vec y_rnea(nv), y_crba(nv * (nv + 1) / 2), y_aba(nv), y_minv(nv * (nv + 1) / 2), y_drnea(3 * nv * nv), y_daba(3 * nv * nv);
  auto fill = [&](int k, const Vec& third) {
    x.head(nq) = qs[k];
    x.segment(nq, nv) = vs[k];
    x.tail(nv) = third;
  };

  if (wanted("rnea")) {
    Case c;
    typedef int (*F)(const double*, const double*, const double*, double*);
    F f = (F)sym("rnea");
    if (set_up_pin) {
      g_rnea.reset(new Exposed<CodeGenRNEA<double>>(model));
      prepare(*g_rnea, c);
    }
    c.pin = [&](int k) { g_rnea->evalFunction(qs[k], vs[k], as[k]); };
    c.pin_raw = [&](int k) { fill(k, as[k]); g_rnea->raw(x, y_rnea); };
    c.ours = [&, f](int k) { f(qs[k].data(), vs[k].data(), as[k].data(), tau.data()); };
    c.pin_out = [&]() { return std::vector<double>(y_rnea.data(), y_rnea.data() + nv); };
    c.our_out = [&]() { return std::vector<double>(tau.data(), tau.data() + nv); };
    cases["rnea"] = c;
    order.push_back("rnea");
  }
  if (wanted("crba")) {
    Case c;
    typedef int (*F)(const double*, double*);
    F f = (F)sym("crba");
    if (set_up_pin) {
      g_crba.reset(new Exposed<CodeGenCRBA<double>>(model));
      prepare(*g_crba, c);
    }
    c.pin = [&](int k) { g_crba->evalFunction(qs[k]); };
    c.pin_raw = [&](int k) { xq = qs[k]; g_crba->raw(xq, y_crba); };
    c.ours = [&, f](int k) { f(qs[k].data(), M.data()); };
    c.pin_out = [&]() { return std::vector<double>(y_crba.data(), y_crba.data() + y_crba.size()); };
    c.our_out = [&]() { return upper(M.data(), true); };
    cases["crba"] = c;
    order.push_back("crba");
  }
  if (wanted("aba")) {
    Case c;
    typedef int (*F)(const double*, const double*, const double*, double*);
    F f = (F)sym("aba");
    if (set_up_pin) {
      g_aba.reset(new Exposed<CodeGenABA<double>>(model));
      prepare(*g_aba, c);
    }
    c.pin = [&](int k) { g_aba->evalFunction(qs[k], vs[k], taus[k]); };
    c.pin_raw = [&](int k) { fill(k, taus[k]); g_aba->raw(x, y_aba); };
    c.ours = [&, f](int k) { f(qs[k].data(), vs[k].data(), taus[k].data(), qdd.data()); };
    c.pin_out = [&]() { return std::vector<double>(y_aba.data(), y_aba.data() + nv); };
    c.our_out = [&]() { return std::vector<double>(qdd.data(), qdd.data() + nv); };
    cases["aba"] = c;
    order.push_back("aba");
  }
  if (wanted("minv")) {
    Case c;
    typedef int (*F)(const double*, double*);
    F f = (F)sym("minv");
    if (set_up_pin) {
      g_minv.reset(new Exposed<CodeGenMinv<double>>(model));
      prepare(*g_minv, c);
    }
    c.pin = [&](int k) { g_minv->evalFunction(qs[k]); };
    c.pin_raw = [&](int k) { xq = qs[k]; g_minv->raw(xq, y_minv); };
    c.ours = [&, f](int k) { f(qs[k].data(), Minv.data()); };
    c.pin_out = [&]() { return std::vector<double>(y_minv.data(), y_minv.data() + y_minv.size()); };
    c.our_out = [&]() { return upper(Minv.data(), true); };
    cases["minv"] = c;
    order.push_back("minv");
  }
  // Pinocchio's RNEA derivatives also give dtau/dqdd (its upper triangle is M, the rest is left
  // as zeros); urdyn's give dtau/dq and dtau/dqd, and `rnea_derivatives_with_m` adds urdyn's
  // crba for the same outputs. The comparison is of dtau/dq and dtau/dqd.
  for (const char* key : {"rnea_derivatives", "rnea_derivatives_with_m"}) {
    if (!wanted(key)) continue;
    Case c;
    typedef int (*F)(const double*, const double*, const double*, double*, double*);
    typedef int (*FM)(const double*, double*);
    F f = (F)sym("rnea_derivatives");
    FM fm = std::string(key) == "rnea_derivatives" ? nullptr : (FM)sym("crba");
    if (set_up_pin && !g_drnea) {
      g_drnea.reset(new Exposed<CodeGenRNEADerivatives<double>>(model));
      prepare(*g_drnea, c);
    }
    c.pin = [&](int k) { g_drnea->evalFunction(qs[k], vs[k], as[k]); };
    c.pin_raw = [&](int k) { fill(k, as[k]); g_drnea->raw(x, y_drnea); };
    c.ours = [&, f, fm](int k) {
      f(qs[k].data(), vs[k].data(), as[k].data(), d1.data(), d2.data());
      if (fm) fm(qs[k].data(), M.data());
    };
    c.pin_out = [&]() { return std::vector<double>(y_drnea.data(), y_drnea.data() + 2 * nv * nv); };
    c.our_out = [&]() { return cat({&d1, &d2}); };
    cases[key] = c;
    order.push_back(key);
  }
  if (wanted("aba_derivatives")) {
    Case c;
    typedef int (*F)(const double*, const double*, const double*, double*, double*, double*);
    F f = (F)sym("aba_derivatives");
    if (set_up_pin) {
      g_daba.reset(new Exposed<CodeGenABADerivatives<double>>(model));
      prepare(*g_daba, c);
    }
    c.pin = [&](int k) { g_daba->evalFunction(qs[k], vs[k], taus[k]); };
    c.pin_raw = [&](int k) { fill(k, taus[k]); g_daba->raw(x, y_daba); };
    c.ours = [&, f](int k) { f(qs[k].data(), vs[k].data(), taus[k].data(), d1.data(), d2.data(), d3.data()); };
    c.pin_out = [&]() { return std::vector<double>(y_daba.data(), y_daba.data() + 3 * nv * nv); };
    c.our_out = [&]() { return cat({&d1, &d2, &d3}); };
    cases["aba_derivatives"] = c;
    order.push_back("aba_derivatives");
  }
  if (order.empty()) { std::fprintf(stderr, "no known key in %s\n", argv[6]); return 2; }

  if (counting) {
    const Case& c = cases[order[0]];
    measured_calls(side == "pinocchio" ? c.pin : c.ours, calls);
    std::printf("{\"key\": \"%s\", \"side\": \"%s\", \"calls\": %ld}\n", order[0].c_str(), side.c_str(), calls);
    return 0;
  }

  // The two sides must compute the same numbers.
  std::map<std::string, double> diff;
  for (auto& key : order) {
    Case& c = cases[key];
    double d = 0.0;
    for (int k = 0; k < 64; ++k) {
      c.pin_raw(k);
      c.ours(k);
      std::vector<double> a = c.our_out(), b = c.pin_out();
      if (a.size() != b.size()) { std::fprintf(stderr, "%s: %zu outputs against %zu\n", key.c_str(), a.size(), b.size()); return 1; }
      d = std::max(d, rel_diff(a.data(), b.data(), (long)a.size()));
    }
    diff[key] = d;
    if (!(d < 1e-9)) { std::fprintf(stderr, "%s: urdyn and Pinocchio differ by %.3g (relative)\n", key.c_str(), d); return 1; }
  }

  std::map<std::string, double> best_pin, best_raw, best_ours;
  for (int r = 0; r < rounds; ++r) {
    for (auto& key : order) {
      Case& c = cases[key];
      double p = time_it(c.pin, 10, batch_ms).first, w = time_it(c.pin_raw, 10, batch_ms).first,
             o = time_it(c.ours, 10, batch_ms).first;
      best_pin[key] = r ? std::min(best_pin[key], p) : p;
      best_raw[key] = r ? std::min(best_raw[key], w) : w;
      best_ours[key] = r ? std::min(best_ours[key], o) : o;
    }
  }
  std::printf("{\"robot\": \"%s\", \"nq\": %ld, \"nv\": %ld, \"flags\": \"%s\", \"results\": {", model.name.c_str(), nq, nv, flags.c_str());
  for (size_t i = 0; i < order.size(); ++i) {
    auto& key = order[i];
    std::printf("%s\"%s\": {\"pinocchio_eval_ns\": %.1f, \"pinocchio_generated_ns\": %.1f, \"urdyn_ns\": %.1f, \"generate_compile_s\": %.2f, \"max_rel_diff\": %.3g}",
                i ? ", " : "", key.c_str(), best_pin[key], best_raw[key], best_ours[key], cases[key].generate_s, diff[key]);
  }
  std::printf("}}\n");
  return 0;
}

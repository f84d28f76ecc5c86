// Pinocchio's second-order RNEA derivatives (C++ only: not in its Python bindings), for
// tests/pinocchio/compare.py. Built like benches/pinocchio_bench.cpp against the pip-installed
// Pinocchio.
//
//   second_order ROBOT.urdf fixed|floating < states
//
// Each input line is one state in Pinocchio's coordinates: nq numbers q, nv numbers v, nv
// numbers a. Each output line is the four tensors d2tau_dqdq, d2tau_dvdv, dtau_dqdv,
// dtau_dadq, each as nv³ numbers in the order (i, j, k) with k fastest, i.e. entry
// [(i nv + j) nv + k] = T(i, j, k) of Pinocchio's Eigen::Tensor.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include <pinocchio/algorithm/rnea-second-order-derivatives.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

using namespace pinocchio;

int main(int argc, char** argv) {
  if (argc < 3) { std::fprintf(stderr, "usage: %s ROBOT.urdf fixed|floating < states\n", argv[0]); return 2; }
  Model model;
  if (std::string(argv[2]) == "floating")
    pinocchio::urdf::buildModel(argv[1], JointModelFreeFlyer(), model);
  else
    pinocchio::urdf::buildModel(argv[1], model);
  Data data(model);
  const int nq = model.nq, nv = model.nv;
  Eigen::Tensor<double, 3> t1(nv, nv, nv), t2(nv, nv, nv), t3(nv, nv, nv), t4(nv, nv, nv);
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    Eigen::VectorXd q(nq), v(nv), a(nv);
    for (int i = 0; i < nq; ++i) in >> q[i];
    for (int i = 0; i < nv; ++i) in >> v[i];
    for (int i = 0; i < nv; ++i) in >> a[i];
    if (!in) { std::fprintf(stderr, "bad state line\n"); return 2; }
    t1.setZero(); t2.setZero(); t3.setZero(); t4.setZero();
    ComputeRNEASecondOrderDerivatives(model, data, q, v, a, t1, t2, t3, t4);
    for (auto* t : {&t1, &t2, &t3, &t4})
      for (int i = 0; i < nv; ++i)
        for (int j = 0; j < nv; ++j)
          for (int k = 0; k < nv; ++k) std::printf("%.17g ", (*t)(i, j, k));
    std::printf("\n");
  }
  return 0;
}

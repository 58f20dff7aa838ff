#include "optimization/linear_solver/mumps_ma57_adapter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

// MA57's entry points as Ipopt 3.11 declares them (the adapter's C interface).
extern "C" {
void ma57id_(double* cntl, int* icntl);
void ma57ad_(int* n, int* ne, const int* irn, const int* jcn, int* lkeep, int* keep, int* iwork,
             int* icntl, int* info, double* rinfo);
void ma57bd_(int* n, int* ne, double* a, double* fact, int* lfact, int* ifact, int* lifact,
             int* lkeep, int* keep, int* iwork, int* icntl, double* cntl, int* info, double* rinfo);
void ma57cd_(int* job, int* n, double* fact, int* lfact, int* ifact, int* lifact, int* nrhs,
             double* rhs, int* lrhs, double* work, int* lwork, int* iwork, int* icntl, int* info);
}

namespace caper::opt {
namespace {

// A symmetric matrix as Ipopt hands it over: 1-based triplets of the lower triangle, with the
// diagonal and every third off-diagonal entry split into two summands (duplicates add up).
struct Ma57Triplets {
  std::vector<int> irn, jcn;
  std::vector<double> a;
};

Ma57Triplets Ma57LowerTriplets(const Eigen::MatrixXd& m) {
  Ma57Triplets t;
  int count = 0;
  for (int j = 0; j < m.cols(); ++j) {
    for (int i = j; i < m.rows(); ++i) {
      if (m(i, j) == 0.0 && i != j) continue;
      if (i == j || ++count % 3 == 0) {
        for (int half = 0; half < 2; ++half) {
          t.irn.push_back(i + 1);
          t.jcn.push_back(j + 1);
          t.a.push_back(0.5 * m(i, j));
        }
      } else {
        t.irn.push_back(i + 1);
        t.jcn.push_back(j + 1);
        t.a.push_back(m(i, j));
      }
    }
  }
  return t;
}

// [H Jᵀ; J 0] with H symmetric indefinite (8 x 8) and J 4 x 8 of full rank: 4 + (H's inertia
// on J's null space) negative eigenvalues in general, counted below by an eigensolver.
Eigen::MatrixXd Ma57TestKkt(unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd r = Eigen::MatrixXd::Random(8, 8);
  const Eigen::MatrixXd h = 0.5 * (r + r.transpose());
  const Eigen::MatrixXd j = Eigen::MatrixXd::Random(4, 8);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(12, 12);
  k.topLeftCorner(8, 8) = h;
  k.bottomLeftCorner(4, 8) = j;
  k.topRightCorner(8, 4) = j.transpose();
  return k;
}

int Ma57NegativeEigenvalues(const Eigen::MatrixXd& m) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues();
  return static_cast<int>((ev.array() < 0.0).count());
}

// The calling sequence of Ipopt's Ma57TSolverInterface.
struct Ma57Caller {
  int n = 0, ne = 0, lkeep = 0;
  double cntl[5];
  int icntl[20];
  int info[40];
  double rinfo[20];
  std::vector<int> keep, iwork, ifact;
  std::vector<double> fact;

  void Analyse(const Ma57Triplets& t, int dim) {
    n = dim;
    ne = static_cast<int>(t.a.size());
    lkeep = 5 * n + ne + std::max(n, ne) + 42;
    keep.assign(static_cast<size_t>(lkeep), 0);
    iwork.assign(static_cast<size_t>(5 * n), 0);
    ma57id_(cntl, icntl);
    ma57ad_(&n, &ne, t.irn.data(), t.jcn.data(), &lkeep, keep.data(), iwork.data(), icntl, info,
            rinfo);
    fact.assign(static_cast<size_t>(std::max(info[8], 1)), 0.0);
    ifact.assign(static_cast<size_t>(std::max(info[9], 1)), 0);
  }
  void Factor(std::vector<double> a) {
    int lfact = static_cast<int>(fact.size()), lifact = static_cast<int>(ifact.size());
    cntl[0] = 1e-6;
    ma57bd_(&n, &ne, a.data(), fact.data(), &lfact, ifact.data(), &lifact, &lkeep, keep.data(),
            iwork.data(), icntl, cntl, info, rinfo);
  }
  void Solve(double* rhs, int nrhs, int lrhs) {
    int job = 1, lfact = static_cast<int>(fact.size()), lifact = static_cast<int>(ifact.size());
    int lwork = n * nrhs;
    std::vector<double> work(static_cast<size_t>(lwork));
    ma57cd_(&job, &n, fact.data(), &lfact, ifact.data(), &lifact, &nrhs, rhs, &lrhs, work.data(),
            &lwork, iwork.data(), icntl, info);
  }
};

TEST(MumpsMa57AdapterTest, FactorsAndSolvesManyColumnsInOneCall) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::MatrixXd k = Ma57TestKkt(seed);
    MumpsMa57Session session;
    Ma57Caller ma57;
    ma57.Analyse(Ma57LowerTriplets(k), 12);
    ASSERT_EQ(ma57.info[0], 0);
    ma57.Factor(Ma57LowerTriplets(k).a);
    ASSERT_EQ(ma57.info[0], 0) << session.first_error();
    EXPECT_EQ(ma57.info[23], Ma57NegativeEigenvalues(k)) << "seed " << seed;

    // Three columns, leading dimension 14 (two rows of padding, which must stay untouched).
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(12, 3);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Constant(14, 3, 7.0);
    rhs.topRows(12) = b;
    ma57.Solve(rhs.data(), 3, 14);
    ASSERT_EQ(ma57.info[0], 0);
    const Eigen::MatrixXd x = k.fullPivLu().solve(b);
    EXPECT_LE((rhs.topRows(12) - x).cwiseAbs().maxCoeff(), 1e-10 * x.cwiseAbs().maxCoeff());
    EXPECT_TRUE((rhs.bottomRows(2).array() == 7.0).all());
    EXPECT_EQ(session.factorizations(), 1);
    EXPECT_EQ(session.solve_calls(), 1);
    EXPECT_EQ(session.solved_columns(), 3);
    EXPECT_TRUE(session.first_error().empty());
  }
}

TEST(MumpsMa57AdapterTest, RefactorsWithNewValuesOnTheSamePattern) {
  const Eigen::MatrixXd k1 = Ma57TestKkt(4);
  Eigen::MatrixXd k2 = k1;
  k2.topLeftCorner(8, 8) += 3.0 * Eigen::MatrixXd::Identity(8, 8);  // another inertia, too
  MumpsMa57Session session;
  Ma57Caller ma57;
  ma57.Analyse(Ma57LowerTriplets(k1), 12);
  ma57.Factor(Ma57LowerTriplets(k1).a);
  ma57.Factor(Ma57LowerTriplets(k2).a);
  ASSERT_EQ(ma57.info[0], 0);
  EXPECT_EQ(ma57.info[23], Ma57NegativeEigenvalues(k2));
  Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(12, -1.0, 2.0);
  const Eigen::VectorXd x = k2.fullPivLu().solve(rhs);
  ma57.Solve(rhs.data(), 1, 12);
  EXPECT_LE((rhs - x).cwiseAbs().maxCoeff(), 1e-10 * x.cwiseAbs().maxCoeff());
  EXPECT_EQ(session.factorizations(), 2);
}

TEST(MumpsMa57AdapterTest, SingularMatrixIsRankDeficient) {
  Eigen::MatrixXd k = Ma57TestKkt(5);
  Eigen::MatrixXd pattern = k;
  for (int r : {10, 11}) {  // two constraint rows of zeros: rank 10
    k.row(r).setZero();
    k.col(r).setZero();
    pattern.row(r).setZero();
    pattern.col(r).setZero();
    pattern(r, r) = 1.0;  // keep the diagonal entry in the pattern, with value 0 below
  }
  Ma57Triplets t = Ma57LowerTriplets(pattern);
  for (size_t e = 0; e < t.a.size(); ++e) {
    if (t.irn[e] == t.jcn[e] && t.irn[e] > 10) t.a[e] = 0.0;
  }
  MumpsMa57Session session;
  Ma57Caller ma57;
  ma57.Analyse(t, 12);
  ma57.Factor(t.a);
  EXPECT_EQ(ma57.info[0], 4);  // MA57's "rank deficient", which Ipopt treats as singular
  EXPECT_GE(ma57.info[24], 0);
  EXPECT_LE(ma57.info[24], 10);  // the rank bounds the pivots MUMPS eliminated before stopping
  EXPECT_EQ(session.factorizations(), 0);  // only completed factorizations count
  EXPECT_TRUE(session.first_error().empty());
}

TEST(MumpsMa57AdapterTest, CallsWithoutSessionFailWithoutCrashing) {
  const Eigen::MatrixXd k = Ma57TestKkt(6);
  Ma57Caller ma57;
  ma57.Analyse(Ma57LowerTriplets(k), 12);
  EXPECT_EQ(ma57.info[0], -1);
  ma57.Factor(Ma57LowerTriplets(k).a);
  EXPECT_EQ(ma57.info[0], -1);
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(12);
  ma57.Solve(rhs.data(), 1, 12);
  EXPECT_EQ(ma57.info[0], -1);
  EXPECT_TRUE(rhs.array().isNaN().all());  // Ipopt does not read a solve's INFO
}

TEST(MumpsMa57AdapterTest, HandleFromAnEndedSessionIsRejected) {
  const Eigen::MatrixXd k = Ma57TestKkt(7);
  Ma57Caller ma57;
  {
    MumpsMa57Session first;
    ma57.Analyse(Ma57LowerTriplets(k), 12);
    ASSERT_EQ(ma57.info[0], 0);
  }
  MumpsMa57Session second;
  ma57.Factor(Ma57LowerTriplets(k).a);
  EXPECT_EQ(ma57.info[0], -1);
  EXPECT_EQ(second.first_error(), "ma57bd: a factor handle from another session");
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(12);
  ma57.Solve(rhs.data(), 1, 12);  // a second failure: the first one's text stays
  EXPECT_TRUE(rhs.array().isNaN().all());
  EXPECT_EQ(second.first_error(), "ma57bd: a factor handle from another session");
}

TEST(MumpsMa57AdapterTest, SessionsNest) {
  const Eigen::MatrixXd k = Ma57TestKkt(8);
  MumpsMa57Session outer;
  Ma57Caller ma57;
  ma57.Analyse(Ma57LowerTriplets(k), 12);
  {
    MumpsMa57Session inner;
    ma57.Factor(Ma57LowerTriplets(k).a);  // the outer session's handle, inner session current
    EXPECT_EQ(ma57.info[0], -1);
  }
  ma57.Factor(Ma57LowerTriplets(k).a);  // outer current again
  EXPECT_EQ(ma57.info[0], 0) << outer.first_error();
  EXPECT_EQ(outer.factorizations(), 1);
}

}  // namespace
}  // namespace caper::opt

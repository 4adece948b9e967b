#pragma once
/// \file HarmonicOscillatorModel.hpp
/// \brief Independent damped, forced oscillators as a second-order Thyra model evaluator, the
/// tiny model of the steppers' order-of-accuracy tests (after Tempus' HarmonicOscillatorModel).

#include <cmath>
#include <vector>

#include <Teuchos_Comm.hpp>
#include <Thyra_StateFuncModelEvaluatorBase.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::test {

/// m x'' + c x' + k x = F sin(Omega t), x(0) = x0, x'(0) = v0.
struct Oscillator {
  double m = 1.0, c = 0.0, k = 1.0, F = 0.0, Omega = 0.0, x0 = 0.0, v0 = 0.0;

  /// The exact x(t) (undamped, Omega != omega): free response plus the particular solution
  /// F / (m (omega^2 - Omega^2)) sin(Omega t), matched to x0 and v0.
  double exact(double t) const {
    const double w = std::sqrt(k / m), A = F / (m * (w * w - Omega * Omega));
    return x0 * std::cos(w * t) + (v0 - A * Omega) / w * std::sin(w * t) + A * std::sin(Omega * t);
  }
  double exactRate(double t) const {
    const double w = std::sqrt(k / m), A = F / (m * (w * w - Omega * Omega));
    return -x0 * w * std::sin(w * t) + (v0 - A * Omega) * std::cos(w * t) + A * Omega * std::cos(Omega * t);
  }
};

/// \brief f(x'', x', x, t; p) = M x'' + C x' + K x - p F sin(Omega t), one dof per oscillator,
/// distributed over the ranks of \p comm; W = alpha C + beta K + W_x_dot_dot_coeff M (diagonal).
class HarmonicOscillatorModel : public Thyra::StateFuncModelEvaluatorBase<double> {
 public:
  using MEB = Thyra::ModelEvaluatorBase;

  HarmonicOscillatorModel(std::vector<Oscillator> oscillators, const Teuchos::RCP<const Comm>& comm)
      : osc_(std::move(oscillators)) {
    map_ = rcp(new Map(static_cast<Tpetra::global_size_t>(osc_.size()), 0, comm));
    space_ = Thyra::createVectorSpace<double, LO, GO, Node>(map_);
    auto pMap = rcp(new Map(1, 0, comm, Tpetra::LocallyReplicated));
    pSpace_ = Thyra::createVectorSpace<double, LO, GO, Node>(pMap);
    graph_ = rcp(new CrsGraph(map_, 1));
    for (LO i = 0; i < static_cast<LO>(map_->getNodeNumElements()); ++i) {
      const GO g = map_->getGlobalElement(i);
      graph_->insertGlobalIndices(g, Teuchos::tuple<GO>(g));
    }
    graph_->fillComplete();
    MEB::InArgsSetup<double> in;
    in.setModelEvalDescription("harmonic oscillators");
    in.set_Np(1);
    in.setSupports(MEB::IN_ARG_x);
    in.setSupports(MEB::IN_ARG_x_dot);
    in.setSupports(MEB::IN_ARG_x_dot_dot);
    in.setSupports(MEB::IN_ARG_t);
    in.setSupports(MEB::IN_ARG_alpha);
    in.setSupports(MEB::IN_ARG_beta);
    in.setSupports(MEB::IN_ARG_W_x_dot_dot_coeff);
    inArgs_ = in;
    nominal_ = inArgs_;
    auto x = Thyra::createMember(space_), v = Thyra::createMember(space_);
    auto p = Thyra::createMember(pSpace_);
    Thyra::assign(p.ptr(), 1.0);
    fill(*x, [](const Oscillator& o) { return o.x0; });
    fill(*v, [](const Oscillator& o) { return o.v0; });
    nominal_.set_x(x);
    nominal_.set_x_dot(v);
    nominal_.set_p(0, p);
  }

  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_x_space() const override { return space_; }
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_f_space() const override { return space_; }
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> get_p_space(int) const override { return pSpace_; }
  MEB::InArgs<double> getNominalValues() const override { return nominal_; }
  MEB::InArgs<double> createInArgs() const override { return inArgs_; }
  Teuchos::RCP<Thyra::LinearOpBase<double>> create_W_op() const override {
    auto W = rcp(new CrsMatrix(graph_));
    W->fillComplete();
    return Thyra::createLinearOp<double, LO, GO, Node>(
        Teuchos::rcp_implicit_cast<Tpetra::Operator<double, LO, GO, Node>>(W), space_, space_);
  }
  void reportFinalPoint(const MEB::InArgs<double>&, bool) override {}

 private:
  using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

  template <class Value>
  void fill(Thyra::VectorBase<double>& v, Value value) const {
    auto tv = Extract::getTpetraVector(Teuchos::rcpFromRef(v));
    auto view = tv->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < view.extent(0); ++i) view(i, 0) = value(osc_[map_->getGlobalElement(static_cast<LO>(i))]);
  }
  /// Entry i of an optional vector (0 if null).
  static double entry(const Teuchos::RCP<const Thyra::VectorBase<double>>& v, size_t i) {
    if (is_null(v)) return 0.0;
    return Extract::getConstTpetraVector(v)->getLocalViewHost(Tpetra::Access::ReadOnly)(i, 0);
  }

  MEB::OutArgs<double> createOutArgsImpl() const override {
    MEB::OutArgsSetup<double> out;
    out.setModelEvalDescription("harmonic oscillators");
    out.set_Np_Ng(1, 0);
    out.setSupports(MEB::OUT_ARG_f);
    out.setSupports(MEB::OUT_ARG_W_op);
    return out;
  }

 protected:  // a test model may fail where it likes, then evaluate as this one
  void evalModelImpl(const MEB::InArgs<double>& in, const MEB::OutArgs<double>& out) const override {
    const double t = in.get_t();
    const double p = nonnull(in.get_p(0)) ? Thyra::get_ele(*in.get_p(0), 0) : 1.0;
    const size_t n = map_->getNodeNumElements();
    if (nonnull(out.get_f())) {
      auto f = Extract::getTpetraVector(out.get_f());
      auto fv = f->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t i = 0; i < n; ++i) {
        const Oscillator& o = osc_[map_->getGlobalElement(static_cast<LO>(i))];
        fv(i, 0) = o.m * entry(in.get_x_dot_dot(), i) + o.c * entry(in.get_x_dot(), i) + o.k * entry(in.get_x(), i) -
                   p * o.F * std::sin(o.Omega * t);
      }
    }
    if (nonnull(out.get_W_op())) {
      auto W = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(out.get_W_op()), true);
      W->resumeFill();
      for (size_t i = 0; i < n; ++i) {
        const Oscillator& o = osc_[map_->getGlobalElement(static_cast<LO>(i))];
        const double w = in.get_alpha() * o.c + in.get_beta() * o.k + in.get_W_x_dot_dot_coeff() * o.m;
        const GO g = map_->getGlobalElement(static_cast<LO>(i));
        W->replaceGlobalValues(g, Teuchos::tuple<GO>(g), Teuchos::tuple<double>(w));
      }
      W->fillComplete();
    }
  }

 private:
  std::vector<Oscillator> osc_;
  RCP<const Map> map_;
  RCP<CrsGraph> graph_;
  Teuchos::RCP<const Thyra::VectorSpaceBase<double>> space_, pSpace_;
  MEB::InArgs<double> inArgs_, nominal_;
};

}  // namespace grainbridge::test

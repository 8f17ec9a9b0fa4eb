#include "experiment/types/plants/linear_gaussian_type.h"

#include <memory>

#include "experiment/experiment.h"
#include "experiment/json/value_checks.h"
#include "experiment/types/descriptors.h"
#include "plants/linear_gaussian.h"

// See cart_pole_type.cpp: lupdate extracts the strings by this macro's name.
#define QT_TRANSLATE_NOOP(context, text) text

namespace bps {

namespace {

using internal::CheckFinite;
using internal::CheckSize;
using internal::CheckSymmetricPsd;
using internal::Json;
using Kind = OptionEditorKind;
using P = LinearGaussianParameters;

class LinearGaussianType final : public PlantType {
 public:
  const char* name() const override { return "linear_gaussian"; }
  TypeLabel label() const override {
    return {QT_TRANSLATE_NOOP("OptionSchema", "Linear-Gaussian"),
            QT_TRANSLATE_NOOP("OptionSchema",
                              "s' = A s + B a + w, where J has a closed form: the plant that "
                              "proves the estimators right (SPEC.md 3.4).")};
  }
  const std::vector<OptionEntry>& options() const override {
    static const std::vector<OptionEntry> rows = {
        {"plant.A", "A", "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "State matrix of s_{t+1} = A s_t + B a_t + w_t (SPEC.md 3.4), ds x "
                           "ds."),
         Kind::kMatrix},
        {"plant.B", "B", "", QT_TRANSLATE_NOOP("OptionSchema", "Input matrix, ds x da."),
         Kind::kMatrix},
        {"plant.W", "W", "",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Process-noise covariance, w_t ~ N(0, W), positive semi-definite."),
         Kind::kMatrix, kNoLimit, kNoLimit, true},
        {"plant.m0", "m0", "", QT_TRANSLATE_NOOP("OptionSchema", "Initial mean, s_1 ~ N(m0, S0)."),
         Kind::kVector},
        {"plant.S0", "S0", "",
         QT_TRANSLATE_NOOP("OptionSchema", "Initial covariance, positive semi-definite."),
         Kind::kMatrix, kNoLimit, kNoLimit, true},
        {"plant.dt", QT_TRANSLATE_NOOP("OptionSchema", "Time step"), "s",
         QT_TRANSLATE_NOOP("OptionSchema",
                           "Seconds per step, for time axes only (the model is discrete)."),
         Kind::kNumber, 0, kNoLimit, false, true},
    };
    return rows;
  }
  PlantSpec Read(const internal::ObjectFields& fields) const override {
    fields.RejectUnknownKeys({"type", "A", "B", "W", "m0", "S0", "dt"});
    const std::string required = "required for a linear_gaussian plant";
    P p;
    p.A = internal::ReadMatrix(fields.Require("A", required), fields.PathOf("A"));
    p.B = internal::ReadMatrix(fields.Require("B", required), fields.PathOf("B"));
    p.W = internal::ReadMatrix(fields.Require("W", required), fields.PathOf("W"));
    p.m0 = internal::ReadVector(fields.Require("m0", required), fields.PathOf("m0"));
    p.S0 = internal::ReadMatrix(fields.Require("S0", required), fields.PathOf("S0"));
    if (const Json* value = fields.Find("dt")) {
      p.dt = internal::ReadNumber(*value, fields.PathOf("dt"));
    }
    return PlantSpec(name(), p);
  }
  void Write(const PlantSpec& spec, Json& json) const override {
    const P& p = spec.As<P>();
    json["A"] = internal::MatrixToJson(p.A);
    json["B"] = internal::MatrixToJson(p.B);
    json["W"] = internal::MatrixToJson(p.W);
    json["m0"] = internal::VectorToJson(p.m0);
    json["S0"] = internal::MatrixToJson(p.S0);
    json["dt"] = p.dt;
  }
  void Validate(const PlantSpec& spec) const override {
    const P& p = spec.As<P>();
    const Eigen::MatrixXd& A = p.A;
    if (A.rows() < 1 || A.rows() != A.cols()) {
      throw ExperimentError("plant.A", "expected a square matrix with at least one row, got " +
                                           std::to_string(A.rows()) + "x" +
                                           std::to_string(A.cols()));
    }
    CheckFinite(A, "plant.A");
    const Eigen::Index ds = A.rows();
    if (p.B.rows() != ds || p.B.cols() < 1) {
      throw ExperimentError("plant.B", "expected a " + std::to_string(ds) +
                                           "xda matrix (a row per state, da >= 1 columns), got " +
                                           std::to_string(p.B.rows()) + "x" +
                                           std::to_string(p.B.cols()));
    }
    CheckFinite(p.B, "plant.B");
    CheckSize(p.W, ds, ds, "plant.W");
    CheckSymmetricPsd(p.W, "plant.W");
    CheckSize(p.m0, ds, "plant.m0");
    CheckFinite(p.m0, "plant.m0");
    CheckSize(p.S0, ds, ds, "plant.S0");
    CheckSymmetricPsd(p.S0, "plant.S0");
    internal::CheckPositive(p.dt, "plant.dt");
  }
  PlantDimensions Dimensions(const PlantSpec& spec) const override {
    const P& p = spec.As<P>();
    return {static_cast<int>(p.A.rows()), static_cast<int>(p.B.cols())};
  }
  std::unique_ptr<Plant> Make(const PlantSpec& spec) const override {
    return std::make_unique<LinearGaussianPlant>(spec.As<P>());
  }
};

}  // namespace

const PlantType& LinearGaussianPlantType() {
  static const LinearGaussianType type;
  return type;
}

}  // namespace bps

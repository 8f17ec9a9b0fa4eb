#pragma once
/// One section of an experiment (its plant, policy, reward or algorithm): the name of the
/// section's type and that type's own parameters, held type-erased. The type's descriptor
/// (types/registry.h) reads, writes, checks and builds them; code that knows the type reads
/// them with As<P>() (P is the type's parameter struct, e.g. CartPoleParameters), anything else
/// asks the descriptor. Copying an experiment copies its parameters.

#include <any>
#include <stdexcept>
#include <string>
#include <utility>

namespace bps {

class TypeSpec {
 public:
  TypeSpec() = default;
  template <class P>
  TypeSpec(std::string type, P parameters)
      : type_(std::move(type)), parameters_(std::move(parameters)) {}

  /// The JSON "type" ("cart_pole", "pmmh"); empty for a spec that holds nothing yet.
  const std::string& type() const { return type_; }
  bool empty() const { return type_.empty(); }

  template <class P>
  bool Holds() const {
    return std::any_cast<P>(&parameters_) != nullptr;
  }
  /// The parameters; std::logic_error when they are not a P (a caller that guessed the type
  /// wrong: a programming error, never a user's).
  template <class P>
  const P& As() const {
    if (const P* parameters = std::any_cast<P>(&parameters_)) return *parameters;
    throw std::logic_error("the '" + type_ + "' spec does not hold the parameters asked for");
  }
  template <class P>
  P& As() {
    if (P* parameters = std::any_cast<P>(&parameters_)) return *parameters;
    throw std::logic_error("the '" + type_ + "' spec does not hold the parameters asked for");
  }

 private:
  std::string type_;
  std::any parameters_;
};

/// One kind each, so that a plant's spec cannot be passed where a reward's is expected.
struct PlantSpec : TypeSpec {
  using TypeSpec::TypeSpec;
};
struct PolicySpec : TypeSpec {
  using TypeSpec::TypeSpec;
};
struct RewardSpec : TypeSpec {
  using TypeSpec::TypeSpec;
};
struct AlgorithmSpec : TypeSpec {
  using TypeSpec::TypeSpec;
  /// The iteration count of the type's own options (PMMH proposals, gradient batches,
  /// adaptive-PD runs at most): what `--iterations` and the GUI's override change. Asks the
  /// type's descriptor.
  int iterations() const;
  void set_iterations(int count);
};

}  // namespace bps

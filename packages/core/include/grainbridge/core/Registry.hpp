#pragma once
/// \file Registry.hpp
/// \brief Objects registered by name with their valid parameters (the MOOSE idea): one registry
/// per kind of object (modules, coupling strategies, bond laws, steppers), never a string
/// if/else chain.

#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge {

/// \brief Name -> (description, valid parameters, factory) for one kind of object.
///
/// \tparam Product what the factory returns (a smart pointer to the base class)
/// \tparam Args    what the factory takes (typically the object's parameter list)
///
/// Registration is explicit (a registry is filled by one registration function per package,
/// e.g. registerSteppers()), not by static initialisers: the packages are static libraries, whose
/// unreferenced objects the linker drops.
template <class Product, class... Args>
class Registry {
 public:
  using Factory = std::function<Product(Args...)>;
  using ValidParameters = std::function<Teuchos::RCP<const Teuchos::ParameterList>()>;
  struct Entry {
    std::string description;
    ValidParameters validParameters;
    Factory create;
  };

  /// \param kind what the registry holds, for messages ("stepper", "coupling strategy")
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  /// Adds \p name; a name registered twice is a programming error (std::logic_error).
  void add(const std::string& name, std::string description, ValidParameters validParameters, Factory create) {
    if (!entries_.emplace(name, Entry{std::move(description), std::move(validParameters), std::move(create)}).second)
      throw std::logic_error("grainbridge: " + kind_ + " \"" + name + "\" registered twice");
    order_.push_back(name);
  }

  bool contains(const std::string& name) const { return entries_.count(name) != 0; }

  /// The entry of \p name; InputError naming \p parameterPath and every registered name otherwise.
  const Entry& at(const std::string& name, const std::string& parameterPath) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) {
      std::ostringstream os;
      os << "\"" << parameterPath << "\" = \"" << name << "\" is not a known " << kind_ << "; known:";
      for (const auto& n : order_) os << " \"" << n << "\"";
      throw InputError(os.str());
    }
    return it->second;
  }

  Product create(const std::string& name, const std::string& parameterPath, Args... args) const {
    return at(name, parameterPath).create(std::forward<Args>(args)...);
  }

  /// Names in registration order (for validators and the docs generator).
  const std::vector<std::string>& names() const { return order_; }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::map<std::string, Entry> entries_;
  std::vector<std::string> order_;
};

}  // namespace grainbridge

/// \brief Defines `const RegistryType& accessor()`, the registry filled once, on first use, by
/// `register<Name>(registry)` for every `X(Name)` of the X-macro \p LIST. Each package's registry
/// file (e.g. StepperRegistry.cpp) is then just its list: a new object is one line there.
#define GRAINBRIDGE_DECLARE_REGISTRAR_(Name) void register##Name(GrainbridgeRegistryType_&);
#define GRAINBRIDGE_CALL_REGISTRAR_(Name) register##Name(r);
/// The registrars are declared inside the accessor (each still names the function of the enclosing
/// namespace), so that two registries can share a translation unit (a unity build).
#define GRAINBRIDGE_DEFINE_REGISTRY(RegistryType, accessor, kind, LIST) \
  const RegistryType& accessor() {                                       \
    using GrainbridgeRegistryType_ = RegistryType;                       \
    LIST(GRAINBRIDGE_DECLARE_REGISTRAR_)                                 \
    static const RegistryType registry = [] {                            \
      RegistryType r(kind);                                              \
      LIST(GRAINBRIDGE_CALL_REGISTRAR_)                                  \
      return r;                                                          \
    }();                                                                 \
    return registry;                                                     \
  }

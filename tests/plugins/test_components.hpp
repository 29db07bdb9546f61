#pragma once
// The components the test plugins make, as the host sees them.

#include "lam/core/plugin.hpp"

namespace lam::test {

class BOOST_SYMBOL_VISIBLE Greeter : public Component {
 public:
  virtual std::string greet() const = 0;
};

}  // namespace lam::test

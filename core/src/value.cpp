#include "lam/core/value.hpp"

#include <fmt/format.h>

namespace lam {

CallBox::CallBox(Call call) : call_(std::make_unique<Call>(std::move(call))) {}
CallBox::CallBox(const CallBox& other) : call_(std::make_unique<Call>(*other.call_)) {}
CallBox& CallBox::operator=(const CallBox& other) {
  if (this != &other) call_ = std::make_unique<Call>(*other.call_);
  return *this;
}
CallBox::~CallBox() = default;

const Value* Call::arg(std::string_view arg_name) const {
  for (const Argument& a : args) {
    if (a.name == arg_name) return &a.value;
  }
  return nullptr;
}

namespace {
std::string number(double v) { return fmt::format("{:g}", v); }

struct Printer {
  std::string operator()(const Quantity& q) const { return number(q.value); }
  std::string operator()(const Vector& v) const {
    std::string out = "(";
    for (std::size_t i = 0; i < v.elements.size(); ++i) {
      if (i) out += ", ";
      out += number(v.elements[i].value);
    }
    return out + ")";
  }
  std::string operator()(const Symbol& s) const { return s.name; }
  std::string operator()(const Text& t) const { return "\"" + t.text + "\""; }
  std::string operator()(const CallBox& c) const { return to_string(c.get()); }
};
}  // namespace

std::string to_string(const Value& value) { return std::visit(Printer{}, value.data); }

std::string to_string(const Call& call) {
  std::string out = call.name + "(";
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i) out += ", ";
    if (!call.args[i].name.empty()) out += call.args[i].name + " = ";
    out += to_string(call.args[i].value);
  }
  return out + ")";
}

std::string_view kind_name(const Value& value) {
  switch (value.data.index()) {
    case 0: return "a number";
    case 1: return "a vector";
    case 2: return "a name";
    case 3: return "a string";
    default: return "a call";
  }
}

}  // namespace lam

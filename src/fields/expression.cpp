// muparser behind a small adapter: variables x, y, z and one-line error messages with positions.
#include "fields/expression.hpp"

#include <fmt/format.h>
#include <muParser.h>

#include <cctype>

#include "ila/error.hpp"
#include "ila/fields.hpp"

namespace ila::fields {

namespace {
/// muparser's message without its own position suffix, starting lowercase, no final period.
std::string tidy_message(std::string msg) {
  for (const char* tail : {" found at position", " at position"}) {
    const auto at = msg.find(tail);
    if (at != std::string::npos) msg.erase(at);
  }
  while (!msg.empty() && (msg.back() == '.' || msg.back() == ' ')) msg.pop_back();
  if (!msg.empty()) msg[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(msg[0])));
  return msg;
}

/// "WHAT "TEXT": problem at position N" from a muparser error (N is 1-based, within the text).
std::string describe(const mu::Parser::exception_type& e, const std::string& text,
                     const std::string& what) {
  std::string msg = fmt::format("{} \"{}\": {}", what, text, tidy_message(e.GetMsg()));
  const int pos = e.GetPos();
  if (pos >= 0) {
    const auto column = std::min<std::size_t>(static_cast<std::size_t>(pos) + 1, text.size() + 1);
    msg += fmt::format(" at position {}", column);
  }
  for (char& c : msg)  // the expression itself may span lines; the message must not
    if (c == '\n' || c == '\r') c = ' ';
  return msg;
}
}  // namespace

/// The parser and the storage its variables point to (kept together so they never dangle).
struct Expression::Impl {
  double x = 0;       ///< variable x
  double y = 0;       ///< variable y
  double z = 0;       ///< variable z
  mu::Parser parser;  ///< compiled expression reading x, y, z
  std::string text;   ///< source text, for messages
  std::string what;   ///< what the expression is, for messages
};

Expression::Expression(const std::string& text, const std::string& what)
    : impl_(std::make_unique<Impl>()) {
  impl_->text = text;
  impl_->what = what;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(fmt::format("{} is empty", what));
  try {
    impl_->parser.DefineVar("x", &impl_->x);
    impl_->parser.DefineVar("y", &impl_->y);
    impl_->parser.DefineVar("z", &impl_->z);
    impl_->parser.SetExpr(text);
    // Compile now so that syntax errors surface here, not at the first evaluation.
    impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw InputError(describe(e, text, what));
  }
}

Expression::~Expression() = default;

double Expression::operator()(Vec3 p) {
  impl_->x = p.x;
  impl_->y = p.y;
  impl_->z = p.z;
  try {
    return impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw InputError(describe(e, impl_->text, impl_->what));
  }
}

}  // namespace ila::fields

namespace ila {
void validate_expression(const std::string& expression, const std::string& what) {
  fields::Expression check(expression, what);
}
}  // namespace ila

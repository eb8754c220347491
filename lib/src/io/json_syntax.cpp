#include "io/json_syntax.hpp"

#include <nlohmann/json.hpp>

#include <cstring>

namespace cagecheck::detail {
namespace {

// Accepts every value; records the first syntax error and its byte position.
struct SyntaxOnly : nlohmann::json_sax<nlohmann::json> {
  std::size_t position = 0;
  int id = 0;
  std::string message;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t at, const std::string&,
                   const nlohmann::detail::exception& e) override {
    position = at;
    id = e.id;
    message = e.what();
    return false;
  }
};

bool number_char(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.' || c == 'e' || c == 'E';
}

}  // namespace

std::optional<JsonSyntaxProblem> json_syntax_problem(const std::string& original) {
  std::string text = original;
  // A number too large for a double (id 406) is JSON all the same: it is replaced by 0 for this
  // check (the scene reader reads the original text exactly), and the check goes on.
  for (int overflows = 0; overflows < 100000; ++overflows) {
    SyntaxOnly sax;
    if (nlohmann::json::sax_parse(text, &sax)) return std::nullopt;
    if (sax.id == 406 && sax.position > 0 && sax.position <= text.size()) {
      std::size_t end = sax.position;  // one past the number's last character, or at it
      while (end < text.size() && number_char(text[end])) ++end;
      std::size_t start = std::min(sax.position, text.size());
      while (start > 0 && number_char(text[start - 1])) --start;
      if (start < end) {
        text.replace(start, end - start, std::string(end - start - 1, ' ') + "0");
        continue;
      }
    }
    JsonSyntaxProblem p;
    const std::size_t at = std::min(sax.position > 0 ? sax.position - 1 : 0, original.size());
    for (std::size_t i = 0; i < at; ++i) {
      if (original[i] == '\n') {
        ++p.line;
        p.column = 1;
      } else {
        ++p.column;
      }
    }
    // nlohmann's text starts "[json.exception.parse_error.101] parse error at line 1, column 5: ";
    // the place is given in the scene error's own form, so only the reason is kept.
    const std::size_t colon = sax.message.find(": ", sax.message.find("parse error"));
    p.message = colon == std::string::npos ? sax.message : sax.message.substr(colon + 2);
    return p;
  }
  return std::nullopt;
}

}  // namespace cagecheck::detail

#include "io_step/step_syntax.hpp"

#include <cctype>

#include <fmt/format.h>

#include "base/error.hpp"

namespace brep::io {

namespace {

enum class Token {
  kEnd,        // the end of the file
  kKeyword,    // NAME, !USER_NAME, ISO-10303-21
  kInstance,   // #123
  kSimple,     // a parameter that is one token: $ * number 'string' .ENUM. "0F"
  kOpen,       // (
  kClose,      // )
  kComma,      // ,
  kEquals,     // =
  kSemicolon,  // ;
  kUnchecked,  // & or /: scopes and the like, left to OCCT
};

// A token's kind and the line it starts on.
struct Lexeme {
  Token kind = Token::kEnd;
  std::size_t line = 1;
};

struct SyntaxError {
  std::size_t line;
  std::string what;
};

// Splits Part 21 text into tokens; a malformed token throws a SyntaxError.
class StepLexer {
 public:
  explicit StepLexer(std::string_view text) : text_(text) {}

  Lexeme next() {
    skip_blanks_and_comments();
    Lexeme l{Token::kEnd, line_};
    if (at_ >= text_.size()) return l;
    const char c = text_[at_];
    l.kind = punctuation(c);
    if (l.kind != Token::kEnd) {
      ++at_;
      return l;
    }
    if (c == '\'') {
      string();
    } else if (c == '"') {
      closed_by('"', "binary");
    } else if (c == '.' && at_ + 1 < text_.size() && is_name_start(text_[at_ + 1])) {
      closed_by('.', "enumeration");
    } else if (c == '#') {
      ++at_;
      if (digits() == 0) fail("'#' without an instance number");
      return {Token::kInstance, l.line};
    } else if (c == '+' || c == '-' || c == '.' || std::isdigit(static_cast<unsigned char>(c))) {
      number();
    } else if (is_name_start(c) || c == '!') {
      ++at_;
      while (at_ < text_.size() && (is_name_start(text_[at_]) || std::isdigit(static_cast<unsigned char>(text_[at_])) ||
                                    text_[at_] == '-')) {
        ++at_;
      }
      return {Token::kKeyword, l.line};
    } else {
      fail(fmt::format("unexpected {}", describe(c)));
    }
    l.kind = Token::kSimple;
    return l;
  }

 private:
  static bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }

  static Token punctuation(char c) {
    switch (c) {
      case '(': return Token::kOpen;
      case ')': return Token::kClose;
      case ',': return Token::kComma;
      case '=': return Token::kEquals;
      case ';': return Token::kSemicolon;
      case '$':
      case '*': return Token::kSimple;
      case '&':
      case '/': return Token::kUnchecked;
      default: return Token::kEnd;
    }
  }

  static std::string describe(char c) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b >= 0x7f) return fmt::format("byte 0x{:02x}", b);
    return fmt::format("'{}'", c);
  }

  [[noreturn]] void fail(const std::string& what) const { throw SyntaxError{line_, what}; }

  void advance() {
    if (text_[at_] == '\n') ++line_;
    ++at_;
  }

  void skip_blanks_and_comments() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f') {
        advance();
      } else if (c == '/' && at_ + 1 < text_.size() && text_[at_ + 1] == '*') {
        const std::size_t start = line_;
        at_ += 2;
        while (at_ + 1 < text_.size() && !(text_[at_] == '*' && text_[at_ + 1] == '/')) advance();
        if (at_ + 1 >= text_.size()) throw SyntaxError{start, "a comment that is never closed"};
        at_ += 2;
      } else {
        return;
      }
    }
  }

  // A string, which may run over lines; '' is a quote inside it. Control bytes other than line
  // ends are refused, bytes above ASCII are not (writers put their own encodings there).
  void string() {
    const std::size_t start = line_;
    ++at_;
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\'') {
        if (at_ + 1 < text_.size() && text_[at_ + 1] == '\'') {
          at_ += 2;
          continue;
        }
        ++at_;
        return;
      }
      const auto b = static_cast<unsigned char>(c);
      if ((b < 0x20 && c != '\n' && c != '\r' && c != '\t') || b == 0x7f) fail(fmt::format("{} in a string", describe(c)));
      advance();
    }
    throw SyntaxError{start, "a string that is never closed"};
  }

  void closed_by(char close, const char* what) {
    const std::size_t start = line_;
    ++at_;
    while (at_ < text_.size() && text_[at_] != close) {
      const char c = text_[at_];
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') fail(fmt::format("{} in an {}", describe(c), what));
      ++at_;
    }
    if (at_ >= text_.size()) throw SyntaxError{start, fmt::format("an {} that is never closed", what)};
    ++at_;
  }

  std::size_t digits() {
    const std::size_t start = at_;
    while (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) ++at_;
    return at_ - start;
  }

  void number() {
    if (text_[at_] == '+' || text_[at_] == '-') ++at_;
    std::size_t count = digits();
    if (at_ < text_.size() && text_[at_] == '.') {
      ++at_;
      count += digits();
    }
    if (count == 0) fail("a sign or a point without digits");
    if (at_ < text_.size() && (text_[at_] == 'E' || text_[at_] == 'e')) {
      ++at_;
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) ++at_;
      if (digits() == 0) fail("an exponent without digits");
    }
  }

  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

// Checks statements token by token; throws Unchecked at a construct left to OCCT.
class StepSyntaxChecker {
 public:
  explicit StepSyntaxChecker(std::string_view text) : lexer_(text) {}

  void check() {
    for (Lexeme l = take(); l.kind != Token::kEnd; l = take()) {
      if (l.kind == Token::kKeyword) {
        const Lexeme after = take();
        if (after.kind == Token::kOpen) {
          parameter_list_rest();
          expect(Token::kSemicolon, "';' after a header entity");
        } else if (after.kind != Token::kSemicolon) {
          fail(after, "expected ';' or '(' after a keyword");
        }
      } else if (l.kind == Token::kInstance) {
        expect(Token::kEquals, "'=' after an instance name");
        instance_body();
        expect(Token::kSemicolon, "';' after an instance");
      } else {
        fail(l, "expected a keyword or an instance name (#N) to start a statement");
      }
    }
  }

  struct Unchecked {};

 private:
  Lexeme take() {
    const Lexeme l = lexer_.next();
    if (l.kind == Token::kUnchecked) throw Unchecked{};
    return l;
  }

  [[noreturn]] static void fail(const Lexeme& l, const std::string& what) {
    throw SyntaxError{l.line, l.kind == Token::kEnd ? std::string("the file ends inside a statement") : what};
  }

  void expect(Token kind, const char* what) {
    const Lexeme l = take();
    if (l.kind != kind) fail(l, fmt::format("expected {}", what));
  }

  // NAME(...) or a complex instance (A(...) B(...) ...).
  void instance_body() {
    const Lexeme l = take();
    if (l.kind == Token::kKeyword) {
      expect(Token::kOpen, "'(' after an entity name");
      parameter_list_rest();
      return;
    }
    if (l.kind != Token::kOpen) fail(l, "expected an entity name or '(' after '='");
    std::size_t parts = 0;
    for (Lexeme part = take(); part.kind != Token::kClose; part = take(), ++parts) {
      if (part.kind != Token::kKeyword) fail(part, "expected an entity name inside a complex instance");
      expect(Token::kOpen, "'(' after an entity name");
      parameter_list_rest();
    }
    if (parts == 0) fail(l, "an empty complex instance");
  }

  // The rest of a parameter list whose '(' was taken, nested lists included, without recursion:
  // the depth is bounded by the file, not the stack.
  void parameter_list_rest() {
    enum class Expect { kParameterOrClose, kParameter, kCommaOrClose };
    Expect state = Expect::kParameterOrClose;
    for (std::size_t depth = 1; depth > 0;) {
      const Lexeme l = take();
      if (l.kind == Token::kClose && state != Expect::kParameter) {
        --depth;
        state = Expect::kCommaOrClose;
        continue;
      }
      if (state == Expect::kCommaOrClose) {
        if (l.kind != Token::kComma) fail(l, "expected ',' or ')' after a parameter");
        state = Expect::kParameter;
        continue;
      }
      if (l.kind == Token::kOpen) {
        ++depth;
        state = Expect::kParameterOrClose;
      } else if (l.kind == Token::kKeyword) {
        expect(Token::kOpen, "'(' after the type of a typed parameter");
        ++depth;
        state = Expect::kParameterOrClose;
      } else if (l.kind == Token::kSimple || l.kind == Token::kInstance) {
        state = Expect::kCommaOrClose;
      } else {
        fail(l, state == Expect::kParameter ? "a missing parameter after ','" : "expected a parameter");
      }
    }
  }

  StepLexer lexer_;
};

}  // namespace

void require_step_syntax(const std::string& path, std::string_view text) {
  try {
    StepSyntaxChecker(text).check();
  } catch (const StepSyntaxChecker::Unchecked&) {
    // Scopes and the like: OCCT's parser alone judges the file.
  } catch (const SyntaxError& e) {
    throw Error(ErrorCode::kIo, fmt::format("{}: not a readable STEP file: line {}: {}", path, e.line, e.what));
  }
}

}  // namespace brep::io

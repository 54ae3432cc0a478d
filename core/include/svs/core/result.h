// svs/core/result.h — errors as values.
//
// Decoders, readers and loaders never throw on bad input: they return a
// Result<T> holding either the value or an Error naming what was wrong
// (cesium-native's Result / Filament's precondition split). A codec with its
// own typed failure uses Result<T, ItsFailure> (datalink's Decoded, the NEXRAD
// reader's Level3Result). Programming errors assert instead. Replace with
// std::expected once the toolchain is C++23.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace svs {

enum class ErrorCode {
  kIo,            // file missing, unreadable, short read
  kFormat,        // bytes do not follow the format
  kRange,         // a value is outside what the format or option allows
  kUnsupported,   // valid input we do not handle
  kPlatform,      // EGL / GL / OS facility missing
  kConfig,        // configuration key unknown or value malformed
};

const char* to_string(ErrorCode code) noexcept;

struct Error {
  ErrorCode code = ErrorCode::kFormat;
  std::string message;  // one line, names the file / field / key involved
};

inline Error make_error(ErrorCode code, std::string message) {
  return Error{code, std::move(message)};
}

template <typename T, typename E = Error>
class [[nodiscard]] Result {
 public:
  Result(T value) : storage_(std::move(value)) {}        // NOLINT: implicit by design
  Result(E error) : storage_(std::move(error)) {}        // NOLINT: implicit by design

  bool ok() const noexcept { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const noexcept { return ok(); }

  T& value() & { assert(ok()); return std::get<T>(storage_); }
  const T& value() const& { assert(ok()); return std::get<T>(storage_); }
  T&& value() && { assert(ok()); return std::get<T>(std::move(storage_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const E& error() const& { assert(!ok()); return std::get<E>(storage_); }

 private:
  std::variant<T, E> storage_;
};

// Result<void> analogue.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT
  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  const Error& error() const { assert(!ok_); return error_; }

 private:
  Error error_;
  bool ok_ = true;
};

inline const char* to_string(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::kIo: return "io";
    case ErrorCode::kFormat: return "format";
    case ErrorCode::kRange: return "range";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kPlatform: return "platform";
    case ErrorCode::kConfig: return "config";
  }
  return "unknown";
}

}  // namespace svs

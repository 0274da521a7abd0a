// result.h — environment errors travel as values (no exceptions across module boundaries).
#pragma once
#include <optional>
#include <string>
#include <utility>

namespace bl {

// Who can fix an error: the user (bad input, a flag, a limit given: exit 2) or nobody from the
// command line (the machine cannot: a GPU that stopped, gpu_fault.h: exit 3).
enum class ErrorKind : unsigned char { Input, Machine };

// An error meant for the user: one line, naming the file / JSON path and the reason.
struct Error {
  std::string message;
  ErrorKind kind = ErrorKind::Input;
};

template <class T>
class Result {
 public:
  Result(T value) : m_value(std::move(value)) {}
  Result(Error error) : m_error(std::move(error.message)), m_kind(error.kind) {}
  bool ok() const { return m_value.has_value(); }
  explicit operator bool() const { return ok(); }
  T& value() { return *m_value; }
  const T& value() const { return *m_value; }
  T* operator->() { return &*m_value; }
  const T* operator->() const { return &*m_value; }
  T& operator*() { return *m_value; }
  const T& operator*() const { return *m_value; }
  const std::string& error() const { return m_error; }
  ErrorKind errorKind() const { return m_kind; }
  // The error as a value, to pass on with its kind: `if (!r) return r.failure();`.
  Error failure() const { return Error{m_error, m_kind}; }
  // The same, its message after `context` ("scene.json: ").
  Error failure(const std::string& context) const { return Error{context + m_error, m_kind}; }

 private:
  std::optional<T> m_value;
  std::string m_error;
  ErrorKind m_kind = ErrorKind::Input;
};

// For operations that return nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

// Moves r's value into `out`, or passes its error on: a chain of creations reads
//   Status s = take(m_device, Device::create(options));
//   if (s) s = take(m_commands, CommandContext::create(*m_device));
template <class T, class U>
Status take(T& out, Result<U>&& r) {
  if (!r) return r.failure();
  out = std::move(*r);
  return Ok{};
}

}  // namespace bl

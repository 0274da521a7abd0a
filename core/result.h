// result.h — environment errors travel as values (no exceptions across module boundaries).
#pragma once
#include <optional>
#include <string>
#include <utility>

namespace bl {

// An error meant for the user: one line, naming the file / JSON path and the reason.
struct Error {
  std::string message;
};

template <class T>
class Result {
 public:
  Result(T value) : m_value(std::move(value)) {}
  Result(Error error) : m_error(std::move(error.message)) {}
  bool ok() const { return m_value.has_value(); }
  explicit operator bool() const { return ok(); }
  T& value() { return *m_value; }
  const T& value() const { return *m_value; }
  T* operator->() { return &*m_value; }
  const T* operator->() const { return &*m_value; }
  T& operator*() { return *m_value; }
  const T& operator*() const { return *m_value; }
  const std::string& error() const { return m_error; }

 private:
  std::optional<T> m_value;
  std::string m_error;
};

// For operations that return nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

}  // namespace bl

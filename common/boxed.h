#pragma once
// An optional value held on the heap: a pointer's size in its owner, the value's size only
// where it is present. For the optional parts of samples kept by the million (a 10.5-hour
// track has 2.8 M samples; its covariances and attitude, as std::optional inline, tripled
// its size even where the estimator gives neither). Copies copy the value; it reads like a
// std::optional (bool test, *, ->, value_or, = std::nullopt).
#include <concepts>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

namespace navbench {

template <class T>
class Boxed {
 public:
  Boxed() = default;
  Boxed(std::nullopt_t) {}  // NOLINT: reads as std::optional's
  template <class U>
    requires(std::constructible_from<T, U &&> && !std::same_as<std::remove_cvref_t<U>, Boxed> &&
             !std::same_as<std::remove_cvref_t<U>, std::nullopt_t>)
  Boxed(U&& value) : p_(std::make_unique<T>(std::forward<U>(value))) {}  // NOLINT
  Boxed(const std::optional<T>& value) : p_(value ? std::make_unique<T>(*value) : nullptr) {}  // NOLINT
  Boxed(const Boxed& other) : p_(other.p_ ? std::make_unique<T>(*other.p_) : nullptr) {}
  Boxed(Boxed&&) noexcept = default;
  Boxed& operator=(const Boxed& other) {
    if (this != &other) p_ = other.p_ ? std::make_unique<T>(*other.p_) : nullptr;
    return *this;
  }
  Boxed& operator=(Boxed&&) noexcept = default;
  Boxed& operator=(std::nullopt_t) {
    p_.reset();
    return *this;
  }
  ~Boxed() = default;

  bool has_value() const { return p_ != nullptr; }
  explicit operator bool() const { return has_value(); }
  const T& operator*() const { return *p_; }
  T& operator*() { return *p_; }
  const T* operator->() const { return p_.get(); }
  T* operator->() { return p_.get(); }
  T value_or(T fallback) const { return p_ ? *p_ : std::move(fallback); }

 private:
  std::unique_ptr<T> p_;
};

}  // namespace navbench

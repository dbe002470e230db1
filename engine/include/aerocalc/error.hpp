// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace aerocalc {

/// The one engine error type. `what()` is a message a user can act on
/// ("altitude must be between -5000 m and 90000 m geopotential"); `field()`
/// names the engine argument it is about (empty when none), so the API layer
/// can map it to a JSON pointer.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, std::string field = {})
      : std::runtime_error(message), field_(std::move(field)) {}

  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace aerocalc

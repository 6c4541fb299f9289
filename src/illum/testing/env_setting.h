// SPDX-License-Identifier: Apache-2.0
#pragma once

// An environment variable set (or unset) for a test's duration: what was there is put back
// when the guard goes.

#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

namespace illum::testing {

class EnvSetting {
  public:
    /// `value` null: the variable unset.
    EnvSetting(std::string name, const char* value) : name_(std::move(name)) {
        if (const char* old = std::getenv(name_.c_str())) old_ = old;
        if (value)
            ::setenv(name_.c_str(), value, 1);
        else
            ::unsetenv(name_.c_str());
    }
    ~EnvSetting() {
        if (old_)
            ::setenv(name_.c_str(), old_->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }
    EnvSetting(const EnvSetting&) = delete;
    EnvSetting& operator=(const EnvSetting&) = delete;

  private:
    std::string name_;
    std::optional<std::string> old_;
};

}  // namespace illum::testing

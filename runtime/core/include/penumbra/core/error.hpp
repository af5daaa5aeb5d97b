// Data errors: bad files, bad shaders, missing displays. They are values the caller handles
// (Result<T>), never crashes. Every error is an item of one table (X-macro) so tests assert on the
// item, and the message names the file and the problem for people.
#pragma once

#include <fmt/format.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace penumbra {

#define PENUMBRA_ERROR_CODES(X)                                                                    \
    X(FileNotFound, "file not found")                                                              \
    X(FileUnreadable, "file unreadable")                                                           \
    X(ParseError, "parse error")                                                                   \
    X(InvalidData, "invalid data")                                                                 \
    X(OutOfBounds, "out of bounds")                                                                \
    X(Unsupported, "unsupported")                                                                  \
    X(ShaderCompile, "shader compile error")                                                       \
    X(ShaderLink, "shader link error")                                                             \
    X(IncludeError, "shader include error")                                                        \
    X(NoDisplay, "no display")                                                                     \
    X(ContextUnavailable, "graphics context unavailable")                                          \
    X(GpuError, "GPU error")                                                                       \
    X(ModuleLoad, "module load error")                                                             \
    X(InvalidArgument, "invalid argument")                                                         \
    X(IoError, "I/O error")

enum class Errc {
#define PENUMBRA_ERRC_ENUM(name, text) name,
    PENUMBRA_ERROR_CODES(PENUMBRA_ERRC_ENUM)
#undef PENUMBRA_ERRC_ENUM
};

std::string_view errc_name(Errc code);

struct Error {
    Errc code;
    std::string message; // full sentence for people: names the file and the problem

    template <class... Args>
    static Error make(Errc code, fmt::format_string<Args...> f, Args&&... a) {
        return Error{code, fmt::format(f, std::forward<Args>(a)...)};
    }
};

// A value or an Error. Deliberately small: has_value(), value(), error(), operator bool.
template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : v_(std::move(value)) {}
    Result(Error error) : v_(std::move(error)) {}

    bool has_value() const { return v_.index() == 0; }
    explicit operator bool() const { return has_value(); }

    T& value() & { return std::get<0>(v_); }
    const T& value() const& { return std::get<0>(v_); }
    T&& value() && { return std::get<0>(std::move(v_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    const Error& error() const { return std::get<1>(v_); }

private:
    std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : e_(std::move(error)) {}
    bool has_value() const { return !e_.has_value(); }
    explicit operator bool() const { return has_value(); }
    const Error& error() const { return *e_; }

private:
    std::optional<Error> e_;
};

using Status = Result<void>;

} // namespace penumbra

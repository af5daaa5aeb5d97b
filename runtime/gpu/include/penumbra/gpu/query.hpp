// GL query object: timer (GL_TIME_ELAPSED, GL_TIMESTAMP), occlusion (GL_SAMPLES_PASSED,
// GL_ANY_SAMPLES_PASSED) or primitives. try_result() never stalls; result() waits.
#pragma once

#include "penumbra/gpu/gl_object.hpp"

#include <cstdint>
#include <optional>

namespace penumbra::gpu {

class Query {
public:
    Query() = default;
    static Query create(GLenum target);

    void begin();
    void end();
    void timestamp();                           // glQueryCounter (target must be GL_TIMESTAMP)
    bool available() const;                     // GL_QUERY_RESULT_AVAILABLE
    std::optional<uint64_t> try_result() const; // the result when available, else nullopt
    uint64_t result() const;                    // waits for the result

    GLuint id() const { return name_.get(); }
    GLenum target() const { return target_; }
    bool active() const { return active_; }
    bool issued() const { return issued_; } // begun and ended at least once
    explicit operator bool() const { return bool(name_); }

private:
    GlName<detail::delete_query> name_;
    GLenum target_ = 0;
    bool active_ = false, issued_ = false;
};

} // namespace penumbra::gpu

// Query: glCreateQueries; results through GL_QUERY_RESULT(_AVAILABLE).
#include "penumbra/gpu/query.hpp"

#include "penumbra/core/check.hpp"

namespace penumbra::gpu {

Query Query::create(GLenum target) {
    GLuint id = 0;
    glCreateQueries(target, 1, &id);
    Query q;
    q.name_ = GlName<detail::delete_query>(id);
    q.target_ = target;
    return q;
}

void Query::begin() {
    PENUMBRA_CHECK(name_ && !active_, "begin of an empty or active query");
    PENUMBRA_CHECK(target_ != GL_TIMESTAMP, "a GL_TIMESTAMP query uses timestamp()");
    glBeginQuery(target_, name_.get());
    active_ = true;
}

void Query::end() {
    PENUMBRA_CHECK(active_, "end of a query that was not begun");
    glEndQuery(target_);
    active_ = false;
    issued_ = true;
}

void Query::timestamp() {
    PENUMBRA_CHECK(name_ && target_ == GL_TIMESTAMP, "timestamp() needs a GL_TIMESTAMP query");
    glQueryCounter(name_.get(), GL_TIMESTAMP);
    issued_ = true;
}

bool Query::available() const {
    if (!issued_ || active_) return false;
    GLint ready = 0;
    glGetQueryObjectiv(name_.get(), GL_QUERY_RESULT_AVAILABLE, &ready);
    return ready != 0;
}

std::optional<uint64_t> Query::try_result() const {
    if (!available()) return std::nullopt;
    GLuint64 v = 0;
    glGetQueryObjectui64v(name_.get(), GL_QUERY_RESULT, &v);
    return uint64_t(v);
}

uint64_t Query::result() const {
    PENUMBRA_CHECK(issued_ && !active_, "result of a query never ended");
    GLuint64 v = 0;
    glGetQueryObjectui64v(name_.get(), GL_QUERY_RESULT, &v);
    return uint64_t(v);
}

} // namespace penumbra::gpu

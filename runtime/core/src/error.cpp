#include "penumbra/core/error.hpp"

namespace penumbra {

std::string_view errc_name(Errc code) {
    switch (code) {
#define PENUMBRA_ERRC_NAME(name, text)                                                             \
    case Errc::name:                                                                               \
        return text;
        PENUMBRA_ERROR_CODES(PENUMBRA_ERRC_NAME)
#undef PENUMBRA_ERRC_NAME
    }
    return "unknown error";
}

} // namespace penumbra

// The one C++ part of the "sticky" test module: a static local in an inline function, which GCC
// emits as a STB_GNU_UNIQUE object unless -fno-gnu-unique is given. glibc then never unmaps the
// library, which is what the Reloader's /proc/self/maps check must notice.
inline int& sticky_storage() {
    static int value = 0;
    return value;
}

extern "C" int sticky_counter() {
    sticky_storage() += 1; // a side effect, so the object is emitted
    return 0;
}

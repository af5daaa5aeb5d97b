// The skin_fast block loop, included once per instruction set inside namespace
// penumbra::animation::detail::<isa> (skinning_fast_sse2.cpp: the x86-64 baseline;
// skinning_fast_avx2.cpp: built with -mavx2 -mfma, chosen at run time when the CPU has them).
// With FMA the blend of step (1) is two fused multiply-adds per influence per vertex (rows 0-1 in
// one 256-bit register, row 2 in a 128-bit one) instead of six SSE operations.
//
// Per block of four vertices: (1) blend each vertex's joint matrices as three 4-float rows of
// the affine 3x4 (one register per row, a broadcast weight per influence); (2) transpose the
// four vertices' rows into structure of arrays, twelve registers each holding one matrix
// element of the four vertices; (3) transform positions and normals four at a time with no
// horizontal operations; (4) transpose back and store. Step (1) is most of the work.
// No include guard: meant to be included more than once, in different namespaces.

// Three registers holding 4 packed vec3 (x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3) to
// x, y, z of the four vertices.
inline void aos_to_soa(__m128 a, __m128 b, __m128 c, __m128& x, __m128& y, __m128& z) {
    const __m128 b2c1 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(0, 1, 0, 2)); // b2 . c1 .
    x = _mm_shuffle_ps(a, b2c1, _MM_SHUFFLE(2, 0, 3, 0));              // a0 a3 b2 c1
    const __m128 a1b0 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 0, 1)); // a1 . b0 .
    const __m128 b3c2 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(0, 2, 0, 3)); // b3 . c2 .
    y = _mm_shuffle_ps(a1b0, b3c2, _MM_SHUFFLE(2, 0, 2, 0));           // a1 b0 b3 c2
    const __m128 a2b1 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 1, 0, 2)); // a2 . b1 .
    z = _mm_shuffle_ps(a2b1, c, _MM_SHUFFLE(3, 0, 2, 0));              // a2 b1 c0 c3
}

// The inverse of aos_to_soa.
inline void soa_to_aos(__m128 x, __m128 y, __m128 z, __m128& a, __m128& b, __m128& c) {
    const __m128 xy01 = _mm_unpacklo_ps(x, y);                         // x0 y0 x1 y1
    const __m128 xy23 = _mm_unpackhi_ps(x, y);                         // x2 y2 x3 y3
    const __m128 z0x1 = _mm_shuffle_ps(z, x, _MM_SHUFFLE(0, 1, 0, 0)); // z0 . x1 .
    a = _mm_shuffle_ps(xy01, z0x1, _MM_SHUFFLE(2, 0, 1, 0));           // x0 y0 z0 x1
    const __m128 y1z1 = _mm_shuffle_ps(y, z, _MM_SHUFFLE(0, 1, 0, 1)); // y1 . z1 .
    b = _mm_shuffle_ps(y1z1, xy23, _MM_SHUFFLE(1, 0, 2, 0));           // y1 z1 x2 y2
    const __m128 z2x3 = _mm_shuffle_ps(z, x, _MM_SHUFFLE(0, 3, 0, 2)); // z2 . x3 .
    const __m128 y3z3 = _mm_shuffle_ps(y, z, _MM_SHUFFLE(0, 3, 0, 3)); // y3 . z3 .
    c = _mm_shuffle_ps(z2x3, y3z3, _MM_SHUFFLE(2, 0, 2, 0));           // z2 x3 y3 z3
}

// m[r][c]: element (row r, column c) of the blended matrices of the block's four vertices.
struct BlockMatrices {
    __m128 m[3][4];
};

// Steps (1) and (2) for a block with K influence slots. Lane by lane: three accumulators live
// at a time, so nothing spills.
#if defined(__FMA__) && defined(__AVX2__)
template <int K>
inline void blend_block(const Palette& pal, const uint8_t* joints, const float* weights,
                        BlockMatrices& out) {
    __m128 rows[3][4]; // [row][lane]
    for (int l = 0; l < 4; ++l) {
        const float* m = pal.rows[joints[l]].r[0];
        const __m256 w = _mm256_broadcast_ss(weights + l);
        __m256 r01 = _mm256_mul_ps(w, _mm256_load_ps(m)); // rows 0 and 1
        __m128 r2 = _mm_mul_ps(_mm256_castps256_ps128(w), _mm_load_ps(m + 8));
#pragma GCC unroll 8
        for (int s = 1; s < K; ++s) {
            const float* ms = pal.rows[joints[4 * s + l]].r[0];
            const __m256 ws = _mm256_broadcast_ss(weights + 4 * s + l);
            r01 = _mm256_fmadd_ps(ws, _mm256_load_ps(ms), r01);
            r2 = _mm_fmadd_ps(_mm256_castps256_ps128(ws), _mm_load_ps(ms + 8), r2);
        }
        rows[0][l] = _mm256_castps256_ps128(r01);
        rows[1][l] = _mm256_extractf128_ps(r01, 1);
        rows[2][l] = r2;
    }
    for (int r = 0; r < 3; ++r) {
        _MM_TRANSPOSE4_PS(rows[r][0], rows[r][1], rows[r][2], rows[r][3]);
        for (int c = 0; c < 4; ++c)
            out.m[r][c] = rows[r][c];
    }
}
#else
template <int K>
inline void blend_block(const Palette& pal, const uint8_t* joints, const float* weights,
                        BlockMatrices& out) {
    __m128 rows[3][4]; // [row][lane]
    for (int l = 0; l < 4; ++l) {
        const float* m = pal.rows[joints[l]].r[0];
        const __m128 w = _mm_load1_ps(weights + l);
        __m128 r0 = _mm_mul_ps(w, _mm_load_ps(m));
        __m128 r1 = _mm_mul_ps(w, _mm_load_ps(m + 4));
        __m128 r2 = _mm_mul_ps(w, _mm_load_ps(m + 8));
#pragma GCC unroll 8
        for (int s = 1; s < K; ++s) {
            const float* ms = pal.rows[joints[4 * s + l]].r[0];
            const __m128 ws = _mm_load1_ps(weights + 4 * s + l);
            r0 = _mm_add_ps(r0, _mm_mul_ps(ws, _mm_load_ps(ms)));
            r1 = _mm_add_ps(r1, _mm_mul_ps(ws, _mm_load_ps(ms + 4)));
            r2 = _mm_add_ps(r2, _mm_mul_ps(ws, _mm_load_ps(ms + 8)));
        }
        rows[0][l] = r0;
        rows[1][l] = r1;
        rows[2][l] = r2;
    }
    for (int r = 0; r < 3; ++r) {
        _MM_TRANSPOSE4_PS(rows[r][0], rows[r][1], rows[r][2], rows[r][3]);
        for (int c = 0; c < 4; ++c)
            out.m[r][c] = rows[r][c];
    }
}
#endif

inline __m128 madd3(__m128 a0, __m128 x, __m128 a1, __m128 y, __m128 a2, __m128 z) {
#if defined(__FMA__)
    return _mm_fmadd_ps(a0, x, _mm_fmadd_ps(a1, y, _mm_mul_ps(a2, z)));
#else
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, x), _mm_mul_ps(a1, y)), _mm_mul_ps(a2, z));
#endif
}

// Step (3) for positions: the same operation order as glm's mat4 * vec4 (x c0 + y c1) +
// (z c2 + c3), so results match skin_reference closely.
inline void transform_positions(const BlockMatrices& b, __m128& x, __m128& y, __m128& z) {
    __m128 o[3];
    for (int r = 0; r < 3; ++r)
        o[r] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(b.m[r][0], x), _mm_mul_ps(b.m[r][1], y)),
                          _mm_add_ps(_mm_mul_ps(b.m[r][2], z), b.m[r][3]));
    x = o[0];
    y = o[1];
    z = o[2];
}

// Step (3) for normals, normalised; a singular matrix or a zero result gives zero normals.
inline void transform_normals(const BlockMatrices& b, NormalMode mode, __m128& x, __m128& y,
                              __m128& z) {
    const auto& m = b.m;
    __m128 nx, ny, nz;
    __m128 keep = _mm_castsi128_ps(_mm_set1_epi32(-1));
    if (mode == NormalMode::InverseTranspose) {
        // The cofactor matrix C = det * inverse-transpose; C n has the right direction when
        // multiplied by sign(det), and normalising removes |det|.
        auto cof = [](__m128 a, __m128 d, __m128 b_, __m128 c) {
#if defined(__FMA__)
            return _mm_fmsub_ps(a, d, _mm_mul_ps(b_, c));
#else
            return _mm_sub_ps(_mm_mul_ps(a, d), _mm_mul_ps(b_, c));
#endif
        };
        const __m128 c00 = cof(m[1][1], m[2][2], m[1][2], m[2][1]);
        const __m128 c01 = cof(m[1][2], m[2][0], m[1][0], m[2][2]);
        const __m128 c02 = cof(m[1][0], m[2][1], m[1][1], m[2][0]);
        const __m128 c10 = cof(m[0][2], m[2][1], m[0][1], m[2][2]);
        const __m128 c11 = cof(m[0][0], m[2][2], m[0][2], m[2][0]);
        const __m128 c12 = cof(m[0][1], m[2][0], m[0][0], m[2][1]);
        const __m128 c20 = cof(m[0][1], m[1][2], m[0][2], m[1][1]);
        const __m128 c21 = cof(m[0][2], m[1][0], m[0][0], m[1][2]);
        const __m128 c22 = cof(m[0][0], m[1][1], m[0][1], m[1][0]);
        const __m128 det = madd3(m[0][0], c00, m[0][1], c01, m[0][2], c02);
        const __m128 sign = _mm_and_ps(det, _mm_castsi128_ps(_mm_set1_epi32(int(0x80000000u))));
        keep = _mm_cmpneq_ps(det, _mm_setzero_ps());
        nx = _mm_xor_ps(madd3(c00, x, c01, y, c02, z), sign);
        ny = _mm_xor_ps(madd3(c10, x, c11, y, c12, z), sign);
        nz = _mm_xor_ps(madd3(c20, x, c21, y, c22, z), sign);
    } else {
        nx = madd3(m[0][0], x, m[0][1], y, m[0][2], z);
        ny = madd3(m[1][0], x, m[1][1], y, m[1][2], z);
        nz = madd3(m[2][0], x, m[2][1], y, m[2][2], z);
    }
    const __m128 len2 = madd3(nx, nx, ny, ny, nz, nz);
    keep = _mm_and_ps(keep, _mm_cmpgt_ps(len2, _mm_setzero_ps()));
    // 1/sqrt: the 12-bit estimate and one Newton-Raphson step, r' = r (1.5 - 0.5 x r^2), good
    // to about 1e-7 relative (the tests ask 1e-5 of the reference's exact sqrt and division).
    const __m128 x2 = _mm_max_ps(len2, _mm_set1_ps(1e-30f));
    const __m128 r = _mm_rsqrt_ps(x2);
    const __m128 rr = _mm_mul_ps(_mm_mul_ps(r, r), _mm_mul_ps(x2, _mm_set1_ps(0.5f)));
    const __m128 inv = _mm_and_ps(_mm_mul_ps(r, _mm_sub_ps(_mm_set1_ps(1.5f), rr)), keep);
    x = _mm_mul_ps(nx, inv);
    y = _mm_mul_ps(ny, inv);
    z = _mm_mul_ps(nz, inv);
}

inline void load3(const glm::vec3* p, __m128& x, __m128& y, __m128& z) {
    const float* f = &p->x;
    aos_to_soa(_mm_loadu_ps(f), _mm_loadu_ps(f + 4), _mm_loadu_ps(f + 8), x, y, z);
}

inline void store3(glm::vec3* p, __m128 x, __m128 y, __m128 z) {
    __m128 a, b, c;
    soa_to_aos(x, y, z, a, b, c);
    float* f = &p->x;
    _mm_storeu_ps(f, a);
    _mm_storeu_ps(f + 4, b);
    _mm_storeu_ps(f + 8, c);
}

// One block of K influence slots whose four vertices lie at src/dst (full blocks read and
// write in place; the last, partial block goes through 4-vertex scratch copies). One
// instantiation per K keeps the blended matrices in registers where they fit.
template <int K>
void skin_block_k(const Job& job, size_t b, const glm::vec3* sp, const glm::vec3* sn, glm::vec3* dp,
                  glm::vec3* dn) {
    const SkinningInput& in = *job.input;
    const size_t first = size_t(in.block_first[b]) * 4;
    BlockMatrices m;
    blend_block<K>(*job.palette, &in.joints[first], &in.weights[first], m);
    __m128 x, y, z;
    load3(sp, x, y, z);
    transform_positions(m, x, y, z);
    store3(dp, x, y, z);
    if (sn) {
        load3(sn, x, y, z);
        transform_normals(m, job.mode, x, y, z);
        store3(dn, x, y, z);
    }
}

using BlockFn = void (*)(const Job&, size_t, const glm::vec3*, const glm::vec3*, glm::vec3*,
                         glm::vec3*);
constexpr BlockFn kBlock[limits::kMaxInfluences + 1] = {
    nullptr,         skin_block_k<1>, skin_block_k<2>, skin_block_k<3>, skin_block_k<4>,
    skin_block_k<5>, skin_block_k<6>, skin_block_k<7>, skin_block_k<8>,
};

inline void skin_block(const Job& job, size_t b, const glm::vec3* sp, const glm::vec3* sn,
                       glm::vec3* dp, glm::vec3* dn) {
    kBlock[job.input->block_slots[b]](job, b, sp, sn, dp, dn);
}

void skin_blocks(const Job& job, size_t b0, size_t b1) {
    const size_t n = job.input->vertex_count;
    for (size_t b = b0; b < b1; ++b) {
        const size_t v = b * 4;
        if (v + 4 <= n) {
            skin_block(job, b, job.src_pos + v, job.src_nrm ? job.src_nrm + v : nullptr,
                       job.dst_pos + v, job.dst_nrm ? job.dst_nrm + v : nullptr);
            continue;
        }
        const size_t count = n - v;
        glm::vec3 sp[4]{}, sn[4]{}, dp[4], dn[4];
        std::copy(job.src_pos + v, job.src_pos + n, sp);
        if (job.src_nrm) std::copy(job.src_nrm + v, job.src_nrm + n, sn);
        skin_block(job, b, sp, job.src_nrm ? sn : nullptr, dp, dn);
        std::copy(dp, dp + count, job.dst_pos + v);
        if (job.src_nrm) std::copy(dn, dn + count, job.dst_nrm + v);
    }
}

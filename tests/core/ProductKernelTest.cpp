// The evaluator's matrix product kernels: the AVX-512 kernel (run where the CPU has it) and the
// AVX2 kernel against a double-precision product and against each other, and the run-time CPU
// check against the kernel's own flags in /proc/cpuinfo.
#include "evaluation/ProductKernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace seastate::core::detail;

namespace {

struct Product {
    int rows, cols, depth;
    std::size_t lda, ldb, ldc;
    std::vector<float> a, b;

    Product(int r, int c, int d, unsigned seed)
        : rows(r), cols(c), depth(d), lda(static_cast<std::size_t>(r) + 8),
          ldb(static_cast<std::size_t>(d) + 3), ldc(static_cast<std::size_t>(r) + 16),
          a(lda * static_cast<std::size_t>(d + 1)), b(ldb * static_cast<std::size_t>(c)) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> u(-1.0F, 1.0F);
        for (float& x : a) {
            x = u(rng);
        }
        for (float& x : b) {
            x = u(rng);
        }
    }

    // C with a NaN sentinel outside the rows x cols block, to catch writes past it.
    std::vector<float> run(bool wide) const {
        std::vector<float> c(ldc * static_cast<std::size_t>(cols), std::nanf(""));
        multiply(a.data(), lda, b.data(), ldb, c.data(), ldc, rows, cols, depth, wide);
        return c;
    }
    std::vector<float> runAvx2() const {
        std::vector<float> c(ldc * static_cast<std::size_t>(cols), std::nanf(""));
        multiplyAvx2(a.data(), lda, b.data(), ldb, c.data(), ldc, rows, cols, depth);
        return c;
    }

    // |C - A B| against the double product: each element is a float FMA chain of `depth` terms
    // of magnitude <= 1, whose rounding error is at most depth * 2^-24 * sum |a b| (Higham 2002,
    // eq. 3.5, with one rounding per FMA).
    void expectNearExact(const std::vector<float>& c) const {
        for (int j = 0; j < cols; ++j) {
            for (int i = 0; i < rows; ++i) {
                double exact = 0.0, magnitude = 0.0;
                for (int k = 0; k < depth; ++k) {
                    const double term = static_cast<double>(a[i + k * lda]) * b[k + j * ldb];
                    exact += term;
                    magnitude += std::abs(term);
                }
                const float got = c[i + j * ldc];
                ASSERT_NEAR(got, exact, depth * 0x1p-24 * magnitude + 1e-30)
                    << rows << "x" << cols << "x" << depth << " at " << i << "," << j;
            }
            for (auto i = static_cast<std::size_t>(rows); i < ldc; ++i) {
                ASSERT_TRUE(std::isnan(c[i + j * ldc])) << "wrote row " << i << " of column " << j;
            }
        }
    }
};

// Shapes over the kernels' panels: 32-, 16- and 8-row blocks and 1 to 6 columns in a panel.
const int kRows[] = {8, 16, 24, 32, 40, 56, 104};
const int kCols[] = {1, 5, 6, 7, 13};
const int kDepths[] = {0, 1, 9, 64, 333};

bool cpuinfoHasAvx512() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("flags", 0) == 0) {
            std::istringstream words(line);
            std::string word;
            int found = 0;
            while (words >> word) {
                found += word == "avx512f" || word == "avx512dq" || word == "avx512bw" ||
                                 word == "avx512vl"
                             ? 1
                             : 0;
            }
            return found == 4;
        }
    }
    return false;
}

} // namespace

TEST(ProductKernel, CpuCheckAgreesWithTheKernelsFlags) {
    std::ifstream probe("/proc/cpuinfo");
    if (!probe) {
        GTEST_SKIP() << "no /proc/cpuinfo";
    }
    EXPECT_EQ(hasAvx512(), cpuinfoHasAvx512());
}

TEST(ProductKernel, Avx2PathMatchesTheDoubleProduct) {
    unsigned seed = 1;
    for (int rows : kRows) {
        for (int cols : kCols) {
            for (int depth : kDepths) {
                const Product p(rows, cols, depth, seed++);
                p.expectNearExact(p.run(false));
            }
        }
    }
}

TEST(ProductKernel, WidePathMatchesTheDoubleProductAndAvx2BitForBit) {
    if (!hasAvx512()) {
        GTEST_SKIP() << "this CPU has no AVX-512: the wide path is the AVX2 path";
    }
    unsigned seed = 100;
    for (int rows : kRows) {
        for (int cols : kCols) {
            for (int depth : kDepths) {
                const Product p(rows, cols, depth, seed++);
                const std::vector<float> wide = p.run(true);
                p.expectNearExact(wide);
                // One FMA chain over depth per element in both kernels: the same roundings.
                const std::vector<float> narrow = p.runAvx2();
                for (std::size_t i = 0; i < wide.size(); ++i) {
                    if (!std::isnan(narrow[i])) {
                        ASSERT_EQ(wide[i], narrow[i])
                            << rows << "x" << cols << "x" << depth << " element " << i;
                    }
                }
            }
        }
    }
}

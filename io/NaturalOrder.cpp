#include "io/NaturalOrder.h"

#include <cctype>

namespace phasecast::io {

namespace {
bool isDigit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

bool naturalLess(std::string_view a, std::string_view b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (isDigit(a[i]) && isDigit(b[j])) {
            // Compare digit runs by value without converting (runs may exceed any integer type):
            // skip leading zeros, then the longer run is larger, then lexicographic.
            std::size_t ia = i, jb = j;
            while (ia < a.size() && a[ia] == '0') ++ia;
            while (jb < b.size() && b[jb] == '0') ++jb;
            std::size_t ea = ia, eb = jb;
            while (ea < a.size() && isDigit(a[ea])) ++ea;
            while (eb < b.size() && isDigit(b[eb])) ++eb;
            if (ea - ia != eb - jb) return ea - ia < eb - jb;
            const int c = a.substr(ia, ea - ia).compare(b.substr(jb, eb - jb));
            if (c != 0) return c < 0;
            // Equal values: fewer leading zeros first, so the order stays strict.
            if (ea - i != eb - j) return ea - i < eb - j;
            i = ea;
            j = eb;
            continue;
        }
        const int ca = std::tolower(static_cast<unsigned char>(a[i]));
        const int cb = std::tolower(static_cast<unsigned char>(b[j]));
        if (ca != cb) return ca < cb;
        ++i;
        ++j;
    }
    if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
    return a < b;  // differ only in case: a stable, strict tie-break
}

}  // namespace phasecast::io

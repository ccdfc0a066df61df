#include "MatFileCheck.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace handexo::signal {

namespace {

// MAT-file level 5 data types and array classes (MATLAB's "MAT-File Format", 2019)
enum : std::uint32_t {
    miINT8 = 1,
    miUINT8 = 2,
    miINT16 = 3,
    miUINT16 = 4,
    miINT32 = 5,
    miUINT32 = 6,
    miSINGLE = 7,
    miDOUBLE = 9,
    miINT64 = 12,
    miUINT64 = 13,
    miMATRIX = 14,
    miCOMPRESSED = 15,
    miUTF8 = 16,
    miUTF16 = 17,
    miUTF32 = 18,
};
enum : std::uint32_t {
    mxCELL = 1,
    mxSTRUCT = 2,
    mxOBJECT = 3,
    mxCHAR = 4,
    mxSPARSE = 5,
    mxDOUBLE = 6,
    mxUINT64 = 15,
};
constexpr std::uint32_t kComplexFlag = 0x0800;
constexpr int kMaxNesting = 32;  // cells and structs inside each other

// bytes of one element of a numeric data type (0: not a numeric type)
std::uint64_t elementSize(std::uint32_t type) {
    switch (type) {
        case miINT8:
        case miUINT8:
        case miUTF8:
            return 1;
        case miINT16:
        case miUINT16:
        case miUTF16:
            return 2;
        case miINT32:
        case miUINT32:
        case miSINGLE:
        case miUTF32:
            return 4;
        case miDOUBLE:
        case miINT64:
        case miUINT64:
            return 8;
        default:
            return 0;
    }
}

std::uint64_t padded(std::uint64_t n) {
    return (n + 7) / 8 * 8;
}

class Checker {
public:
    Checker(const std::string& path, const ReadLimits& limits, bool swap)
        : m_path(path), m_limits(limits), m_swap(swap) {}

    [[noreturn]] void fail(const std::string& variable, const std::string& why) const {
        throw InputError(
            SourceLocation{m_path, 0}, "", "",
            (variable.empty() ? std::string("a variable") : "variable '" + variable + "'") + ": " +
                why + " (a truncated or corrupt .mat file)");
    }

    std::uint32_t u32(const unsigned char* p) const {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        if (m_swap) v = __builtin_bswap32(v);
        return v;
    }

    struct Tag {
        std::uint32_t type = 0;
        std::uint64_t bytes = 0;  // of the data
        std::uint64_t data = 0;   // offset of the data
        std::uint64_t next = 0;   // offset of what follows (padded)
    };

    // the tag at offset `at` of a block of `size` bytes, its data within the block
    Tag tag(const unsigned char* block, std::uint64_t size, std::uint64_t at,
            const std::string& variable, const char* what) const {
        if (at > size || size - at < 8)
            fail(variable, std::string("its ") + what + " is cut off (" +
                               std::to_string(at > size ? 0 : size - at) +
                               " bytes left of its 8-byte tag)");
        Tag t;
        const std::uint32_t first = u32(block + at);
        if (first >> 16) {  // the small element format: type and size in 4 bytes, data in 4
            t.type = first & 0xFFFF;
            t.bytes = first >> 16;
            t.data = at + 4;
            t.next = at + 8;
            if (t.bytes > 4) fail(variable, std::string("its ") + what + " is malformed");
            return t;
        }
        t.type = first;
        t.bytes = u32(block + at + 4);
        t.data = at + 8;
        if (t.bytes > size - t.data)
            fail(variable, std::string("its ") + what + " declares " + std::to_string(t.bytes) +
                               " bytes but only " + std::to_string(size - t.data) + " are there");
        t.next = std::min(size, t.data + padded(t.bytes));
        return t;
    }

    // one miMATRIX's contents: block[0, size)
    void matrix(const unsigned char* block, std::uint64_t size, std::string variable, int depth) {
        if (size == 0) return;  // an empty cell or field
        if (depth > kMaxNesting)
            fail(variable, "cells and structs nest deeper than " + std::to_string(kMaxNesting));
        const Tag flags = tag(block, size, 0, variable, "array flags");
        if (flags.type != miUINT32 || flags.bytes != 8)
            fail(variable, "its array flags are malformed");
        const std::uint32_t word = u32(block + flags.data);
        const std::uint32_t type = word & 0xFF;
        const bool complex = word & kComplexFlag;
        const Tag dims = tag(block, size, flags.next, variable, "dimensions");
        if (dims.type != miINT32 || dims.bytes < 8 || dims.bytes % 4 != 0 || dims.bytes > 4 * 32)
            fail(variable, "its dimensions are malformed");
        // the element count in double: a product of declared sizes may be beyond any integer
        double elements = 1;
        for (std::uint64_t k = 0; k < dims.bytes; k += 4) {
            const auto d = std::int32_t(u32(block + dims.data + k));
            if (d < 0) fail(variable, "a negative dimension");
            elements *= double(d);
        }
        const Tag name = tag(block, size, dims.next, variable, "name");
        if (name.type != miINT8) fail(variable, "its name is malformed");
        if (variable.empty())
            variable.assign(reinterpret_cast<const char*>(block + name.data), name.bytes);
        if (elements > double(m_limits.maxRows))
            fail(variable, "declares " + number(elements) + " elements, more than the limit of " +
                               std::to_string(m_limits.maxRows) + " (HANDEXO_MAX_ROWS)");
        const std::uint64_t n = std::uint64_t(elements);
        std::uint64_t at = name.next;
        if (type == mxCELL) {
            if (n * 8 > size - at)
                fail(variable, "declares " + std::to_string(n) + " cells in " +
                                   std::to_string(size - at) + " bytes");
            for (std::uint64_t i = 0; i < n; ++i) at = child(block, size, at, variable, depth);
        } else if (type == mxSTRUCT) {
            const Tag length = tag(block, size, at, variable, "field name length");
            if (length.type != miINT32 || length.bytes != 4) fail(variable, "malformed fields");
            const std::uint32_t nameLength = u32(block + length.data);
            const Tag names = tag(block, size, length.next, variable, "field names");
            if (names.type != miINT8 || nameLength == 0 || names.bytes % nameLength != 0)
                fail(variable, "malformed field names");
            const std::uint64_t fields = names.bytes / nameLength;
            at = names.next;
            if (fields * n * 8 > size - at)
                fail(variable, "declares " + std::to_string(fields) + " fields of " +
                                   std::to_string(n) + " elements in " + std::to_string(size - at) +
                                   " bytes");
            for (std::uint64_t i = 0; i < fields * n; ++i)
                at = child(block, size, at, variable, depth);
        } else if (type == mxSPARSE) {
            // row indices, column starts, values (and imaginary values): each within the matrix
            for (int part = 0; part < (complex ? 4 : 3); ++part)
                at = tag(block, size, at, variable, "sparse data").next;
        } else if (type >= mxCHAR && type <= mxUINT64 && type != mxSPARSE) {
            // numeric and char: the data must hold exactly the declared elements
            for (int part = 0; part < (complex ? 2 : 1); ++part) {
                const Tag data = tag(block, size, at, variable, part ? "imaginary part" : "data");
                const std::uint64_t bytes = elementSize(data.type);
                if (!bytes) fail(variable, "its data has an unknown type");
                // (text may be UTF-8 of several bytes a character)
                if (double(data.bytes) != elements * double(bytes) &&
                    !(type == mxCHAR && double(data.bytes) <= 4 * elements))
                    fail(variable, "declares " + std::to_string(n) + " elements (" +
                                       std::to_string(n * bytes) + " bytes) but its data holds " +
                                       std::to_string(data.bytes) + " bytes");
                at = data.next;
            }
        } else {
            fail(variable, type == mxOBJECT ? "is a MATLAB object; save plain numeric vectors"
                                            : "is of a class this reader does not take (" +
                                                  std::to_string(type) + ")");
        }
    }

    // a miMATRIX element inside a cell or struct, at `at`; the offset after it
    std::uint64_t child(const unsigned char* block, std::uint64_t size, std::uint64_t at,
                        const std::string& variable, int depth) {
        const Tag t = tag(block, size, at, variable, "cell or field");
        if (t.type != miMATRIX) fail(variable, "a cell or field that is not an array");
        matrix(block + t.data, t.bytes, variable, depth + 1);
        return t.next;
    }

    // a compressed element: inflated within the limits, then checked as a matrix
    void compressed(const unsigned char* p, std::uint64_t size) {
        std::vector<unsigned char> out;
        z_stream z{};
        if (inflateInit(&z) != Z_OK) fail("", "zlib cannot start");
        z.next_in = const_cast<unsigned char*>(p);
        z.avail_in = uInt(size);
        int status = Z_OK;
        unsigned char chunk[1 << 16];
        while (status != Z_STREAM_END) {
            z.next_out = chunk;
            z.avail_out = sizeof chunk;
            status = inflate(&z, Z_NO_FLUSH);
            if (status != Z_OK && status != Z_STREAM_END) {
                inflateEnd(&z);
                fail(variableOf(out), status == Z_BUF_ERROR
                                          ? "its compressed data ends before its end"
                                          : std::string("its compressed data is corrupt (zlib: ") +
                                                (z.msg ? z.msg : "error") + ")");
            }
            out.insert(out.end(), chunk, chunk + (sizeof chunk - z.avail_out));
            m_inflated += sizeof chunk - z.avail_out;
            if (m_inflated > m_limits.maxDataBytes) {
                inflateEnd(&z);
                fail(variableOf(out), "inflates past the limit of " +
                                          std::to_string(m_limits.maxDataBytes) +
                                          " bytes (HANDEXO_MAX_DATA_BYTES)");
            }
        }
        inflateEnd(&z);
        const Tag t = tag(out.data(), out.size(), 0, "", "compressed variable");
        if (t.type != miMATRIX) fail("", "a compressed element that is not an array");
        if (t.bytes > out.size() - t.data) fail("", "a compressed array is cut off");
        matrix(out.data() + t.data, t.bytes, "", 0);
    }

private:
    static std::string number(double x) {
        char b[32];
        std::snprintf(b, sizeof b, "%.6g", x);
        return b;
    }

    std::string variableOf(const std::vector<unsigned char>& out) const {
        return nameAt(out.data(), out.size());
    }

public:
    // the name of the variable whose miMATRIX tag begins p[0, size), when the bytes reach it
    std::string nameAt(const unsigned char* p, std::uint64_t size) const {
        // tag (8) + flags (16) + dims tag (8) + dims (>= 8) + name tag ...
        if (size < 48) return "";
        const std::uint32_t dimsBytes = u32(p + 28);
        const std::uint64_t at = 32 + padded(dimsBytes);
        if (dimsBytes > 128 || at + 8 > size) return "";
        const std::uint32_t first = u32(p + at);
        const std::uint64_t bytes = first >> 16 ? first >> 16 : u32(p + at + 4);
        const std::uint64_t data = first >> 16 ? at + 4 : at + 8;
        if (bytes > 64 || data + bytes > size) return "";
        return std::string(reinterpret_cast<const char*>(p + data), bytes);
    }

private:
    const std::string& m_path;
    const ReadLimits& m_limits;
    bool m_swap;
    std::uint64_t m_inflated = 0;
};

}  // namespace

void checkMatFile(const std::string& bytes, const std::string& path, const ReadLimits& limits) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    const std::uint64_t size = bytes.size();
    const auto reject = [&](const std::string& why) {
        throw InputError(SourceLocation{path, 0}, "", "", why);
    };
    // the 128-byte header: text, subsystem offset, version 0x0100, endian indicator "IM"/"MI"
    if (size < 128 || bytes.compare(0, 6, "MATLAB") != 0)
        reject(
            "not a MATLAB level-5 .mat file (no header; v4 files are not read: save it with -v7)");
    const bool little = p[126] == 'I' && p[127] == 'M';
    const bool big = p[126] == 'M' && p[127] == 'I';
    if (!little && !big) reject("not a level-5 .mat file (no endian indicator)");
    const unsigned version = little ? p[124] | p[125] << 8 : p[125] | p[124] << 8;
    if (version != 0x0100)
        reject(version == 0x0200 ? "a MATLAB v7.3 (HDF5) .mat file; save it with -v7"
                                 : "an unknown .mat version " + std::to_string(version));
    const bool swap = big;  // this machine is little-endian (x86-64, arm64)
    Checker check(path, limits, swap);
    std::uint64_t at = 128;
    std::uint64_t variables = 0;
    while (at < size) {
        if (++variables > limits.maxColumns)
            reject("more than " + std::to_string(limits.maxColumns) +
                   " variables (HANDEXO_MAX_COLUMNS)");
        if (size - at < 8)
            reject("ends in a partial element (" + std::to_string(size - at) + " bytes at byte " +
                   std::to_string(at) + ")");
        const std::uint32_t type = check.u32(p + at);
        const std::uint64_t length = check.u32(p + at + 4);
        if (length > size - at - 8) {
            // a cut compressed variable names itself as far as its bytes inflate
            if (type == miCOMPRESSED) check.compressed(p + at + 8, size - at - 8);
            const std::string name = type == miMATRIX ? check.nameAt(p + at, size - at) : "";
            reject((name.empty() ? "a variable" : "variable '" + name + "'") + " at byte " +
                   std::to_string(at) + " declares " + std::to_string(length) +
                   " bytes, but the file has only " + std::to_string(size - at - 8) +
                   " more (a truncated file)");
        }
        if (type == miCOMPRESSED) {
            check.compressed(p + at + 8, length);
            at += 8 + length;  // compressed elements are not padded
        } else if (type == miMATRIX) {
            check.matrix(p + at + 8, length, "", 0);
            at += 8 + padded(length);
        } else {
            reject("an element of unknown type " + std::to_string(type) + " at byte " +
                   std::to_string(at));
        }
    }
}

}  // namespace handexo::signal

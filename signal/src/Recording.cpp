#include "handexo/signal/Recording.h"

#include <matio.h>

#include <cerrno>
#include <cstdio>
#include <memory>
#include <mutex>
#include <sstream>

#include "MatFileCheck.h"
#include "handexo/base/AtomicFile.h"
#include "handexo/base/InputFile.h"

namespace handexo::signal {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct MatCloser {
    void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

// a numeric vector variable as doubles; false if it is not one
bool numericVector(const matvar_t& v, std::vector<double>& out) {
    if (v.rank != 2 || (v.dims[0] != 1 && v.dims[1] != 1) || v.isComplex || !v.data) return false;
    const std::size_t n = v.dims[0] * v.dims[1];
    if (n * std::size_t(v.data_size) > v.nbytes) return false;  // less data than declared
    out.resize(n);
    auto copy = [&](auto* p) {
        for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<double>(p[i]);
    };
    switch (v.class_type) {
        case MAT_C_DOUBLE:
            copy(static_cast<const double*>(v.data));
            break;
        case MAT_C_SINGLE:
            copy(static_cast<const float*>(v.data));
            break;
        case MAT_C_INT8:
            copy(static_cast<const mat_int8_t*>(v.data));
            break;
        case MAT_C_UINT8:
            copy(static_cast<const mat_uint8_t*>(v.data));
            break;
        case MAT_C_INT16:
            copy(static_cast<const mat_int16_t*>(v.data));
            break;
        case MAT_C_UINT16:
            copy(static_cast<const mat_uint16_t*>(v.data));
            break;
        case MAT_C_INT32:
            copy(static_cast<const mat_int32_t*>(v.data));
            break;
        case MAT_C_UINT32:
            copy(static_cast<const mat_uint32_t*>(v.data));
            break;
        case MAT_C_INT64:
            copy(static_cast<const mat_int64_t*>(v.data));
            break;
        case MAT_C_UINT64:
            copy(static_cast<const mat_uint64_t*>(v.data));
            break;
        default:
            return false;
    }
    return true;
}

// matio's messages, kept for ours instead of printed (and never an abort: matio's default for
// an error-level message)
thread_local std::string matioMessage;
void keepMatioMessage(int, char* message) {
    matioMessage = message ? message : "";
}

Recording readMat(const std::string& path) {
    static std::once_flag logging;
    std::call_once(logging, [] { Mat_LogInitFunc("handexo", keepMatioMessage); });
    // every declared size checked against the file and the limits before matio allocates
    const ReadLimits& limits = readLimits();
    checkMatFile(
        readInputFile(path, limits.maxDataBytes, "HANDEXO_MAX_DATA_BYTES", {}, "recording file"),
        path, limits);
    matioMessage.clear();
    std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
    if (!mat)
        throw InputError(SourceLocation{path, 0}, "", "",
                         "not a MATLAB .mat file matio can read" +
                             (matioMessage.empty() ? "" : " (" + matioMessage + ")"));
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;
    Diagnostics d;
    auto add = [&](const std::string& name, const matvar_t& v) {
        std::vector<double> x;
        if (!numericVector(v, x)) return;
        if (!columns.empty() && x.size() != columns.front().size()) {
            d.error({path, 0}, "", "",
                    "variable '" + name + "' has " + std::to_string(x.size()) +
                        " elements, expected " + std::to_string(columns.front().size()) +
                        " like '" + names.front() + "'");
            return;
        }
        names.push_back(name);
        columns.push_back(std::move(x));
    };
    while (MatVar info{Mat_VarReadNextInfo(mat.get())}) {
        if (!info->name) continue;
        MatVar v{Mat_VarRead(mat.get(), info->name)};
        if (!v)
            throw InputError(SourceLocation{path, 0}, "", "",
                             std::string("variable '") + info->name + "' cannot be read" +
                                 (matioMessage.empty() ? "" : " (" + matioMessage + ")"));
        if (v->class_type == MAT_C_STRUCT && v->rank == 2 && v->dims[0] * v->dims[1] == 1) {
            const unsigned n = Mat_VarGetNumberOfFields(v.get());
            char* const* fields = Mat_VarGetStructFieldnames(v.get());
            for (unsigned i = 0; i < n; ++i)
                if (matvar_t* f = Mat_VarGetStructFieldByIndex(v.get(), i, 0)) add(fields[i], *f);
        } else {
            add(info->name, *v);
        }
    }
    d.throwIfErrors();
    if (names.empty())
        throw InputError(SourceLocation{path, 0}, "", "",
                         "no numeric vector variables (expected one per column, or a struct of "
                         "them)");
    Recording r;
    r.file = path;
    r.mat = true;
    r.table = Table(names);
    r.table.reserve(columns.front().size());
    std::vector<double> row(names.size());
    for (std::size_t i = 0; i < columns.front().size(); ++i) {
        for (std::size_t c = 0; c < names.size(); ++c) row[c] = columns[c][i];
        r.table.appendRow(row);
    }
    return r;
}

}  // namespace

SourceLocation Recording::where(std::size_t row) const {
    if (mat || row >= rowLines.size()) return {file, 0};
    return {file, rowLines[row]};
}

std::string Recording::rowName(std::size_t row) const {
    return (mat ? "element " : "line ") +
           std::to_string(mat ? row + 1 : (row < rowLines.size() ? rowLines[row] : 0));
}

const std::vector<double>& Recording::require(const std::string& name,
                                              const std::string& role) const {
    if (table.find(name) < 0) {
        std::string list;
        for (const auto& c : table.columns()) list += (list.empty() ? "" : ", ") + c;
        const std::string guess = closestName(name, table.columns());
        throw InputError(SourceLocation{file, mat ? 0 : headerLine}, "", "",
                         "no " + std::string(mat ? "variable" : "column") + " '" + name +
                             "' (expected for " + role + "; the file has: " + list + ")" +
                             (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
    }
    return table.column(name);
}

Recording readRecording(const std::string& path) {
    if (endsWith(path, ".mat")) return readMat(path);
    const std::string text = readInputFile(path, readLimits().maxDataBytes,
                                           "HANDEXO_MAX_DATA_BYTES", {}, "recording file");
    Recording r;
    r.file = path;
    TableLines lines;
    r.table = parseTable(text, path, &lines);
    r.headerLine = lines.header;
    r.rowLines = std::move(lines.rows);
    return r;
}

void writeMat(const Table& table, const std::string& path) {
    const std::string temporary = path + ".tmp.mat";
    {
        std::unique_ptr<mat_t, MatCloser> mat(
            Mat_CreateVer(temporary.c_str(), nullptr, MAT_FT_MAT5));
        if (!mat) throw IoError(path, errno, "its temporary file '" + temporary + "'");
        for (std::size_t c = 0; c < table.columnCount(); ++c) {
            std::string name = table.columns()[c];
            for (auto& ch : name)
                if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
            std::vector<double> data = table.column(c);
            std::size_t dims[2] = {data.size(), 1};
            MatVar v{Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(),
                                   MAT_F_DONT_COPY_DATA)};
            if (!v || Mat_VarWrite(mat.get(), v.get(), MAT_COMPRESSION_ZLIB) != 0)
                throw IoError(path, errno ? errno : EIO, "variable '" + name + "'");
        }
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
        throw IoError(path, errno, "renaming '" + temporary + "' onto it");
}

}  // namespace handexo::signal

#include "VtkReaders.h"

#include "core/Error.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>

#include <cmath>
#include <system_error>

namespace tabletsim::io {

namespace {

template <class Reader>
ImageFields readWith(const std::filesystem::path& file, const std::vector<std::string>& names) {
    vtkNew<Reader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || !image || image->GetNumberOfCells() == 0)
        throw Error(file.string() + ": not readable as VTK image data");
    ImageFields out;
    double origin[3], spacing[3];
    int dims[3];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    image->GetDimensions(dims); // points: cells + 1 per axis
    int extent[6];
    image->GetExtent(extent);
    for (int a = 0; a < 3; ++a) {
        out.grid.origin[std::size_t(a)] = origin[a] + extent[2 * a] * spacing[a];
        out.grid.cells[std::size_t(a)] = dims[a] - 1;
        if (std::abs(spacing[a] - spacing[0]) > 1e-9 * spacing[0])
            throw Error(file.string() + ": its cells are not cubes (spacing " + std::to_string(spacing[0]) + ", " +
                        std::to_string(spacing[1]) + ", " + std::to_string(spacing[2]) + ")");
    }
    out.grid.spacing = spacing[0];
    vtkCellData* cells = image->GetCellData();
    for (const std::string& name : names) {
        vtkDataArray* a = cells->GetArray(name.c_str());
        if (!a) {
            std::string have;
            for (int i = 0; i < cells->GetNumberOfArrays(); ++i)
                have += (i ? ", " : "") + std::string(cells->GetArrayName(i) ? cells->GetArrayName(i) : "?");
            throw Error(file.string() + ": no cell array '" + name + "' (it has: " + (have.empty() ? "none" : have) + ")");
        }
        const int c = a->GetNumberOfComponents();
        std::vector<float> v(std::size_t(a->GetNumberOfTuples()) * std::size_t(c));
        for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
            for (int k = 0; k < c; ++k) v[std::size_t(t) * std::size_t(c) + std::size_t(k)] = float(a->GetComponent(t, k));
        out.fields[name] = std::move(v);
        out.components[name] = c;
    }
    return out;
}

} // namespace

ImageFields readImageData(const std::filesystem::path& file, const std::vector<std::string>& names) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": no such file");
    if (file.extension() == ".pvti") return readWith<vtkXMLPImageDataReader>(file, names);
    return readWith<vtkXMLImageDataReader>(file, names);
}

} // namespace tabletsim::io

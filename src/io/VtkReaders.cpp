#include "VtkReaders.h"

#include "core/Error.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDataArraySelection.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>

#include <cmath>
#include <system_error>

namespace tabletsim::io {

namespace {

// VTK's readers report a bad file or a missing piece to their error event, not by return value.
void onError(vtkObject*, unsigned long, void* failed, void*) { *static_cast<bool*>(failed) = true; }

template <class Reader>
ImageFields readWith(const std::filesystem::path& file, const std::vector<std::pair<std::string, int>>& arrays) {
    vtkNew<Reader> reader;
    bool failed = false;
    vtkNew<vtkCallbackCommand> error;
    error->SetCallback(onError);
    error->SetClientData(&failed);
    reader->AddObserver(vtkCommand::ErrorEvent, error);
    reader->SetFileName(file.c_str());
    reader->UpdateInformation();
    reader->GetCellDataArraySelection()->DisableAllArrays();
    for (const auto& [name, components] : arrays) reader->GetCellDataArraySelection()->EnableArray(name.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (failed || reader->GetErrorCode() != 0 || !image || image->GetNumberOfCells() == 0)
        throw Error(file.string() + ": not readable as VTK image data (or one of its pieces is missing or damaged)");
    ImageFields out;
    double origin[3], spacing[3];
    int extent[6];
    image->GetOrigin(origin);
    image->GetSpacing(spacing);
    image->GetExtent(extent); // points: cells + 1 per axis
    std::size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
        out.grid.origin[std::size_t(a)] = origin[a] + extent[2 * a] * spacing[a];
        out.grid.cells[std::size_t(a)] = extent[2 * a + 1] - extent[2 * a];
        cells *= std::size_t(out.grid.cells[std::size_t(a)]);
        if (std::abs(spacing[a] - spacing[0]) > 1e-9 * spacing[0])
            throw Error(file.string() + ": its cells are not cubes (spacing " + std::to_string(spacing[0]) + ", " +
                        std::to_string(spacing[1]) + ", " + std::to_string(spacing[2]) + ")");
    }
    out.grid.spacing = spacing[0];
    vtkCellData* data = image->GetCellData();
    for (const auto& [name, components] : arrays) {
        vtkDataArray* a = data->GetArray(name.c_str());
        if (!a) {
            std::string have;
            const auto selection = reader->GetCellDataArraySelection();
            for (int i = 0; i < selection->GetNumberOfArrays(); ++i)
                have += (i ? ", " : "") + std::string(selection->GetArrayName(i));
            throw Error(file.string() + ": no cell array '" + name + "' (it has: " + (have.empty() ? "none" : have) + ")");
        }
        if (a->GetNumberOfComponents() != components || std::size_t(a->GetNumberOfTuples()) != cells)
            throw Error(file.string() + ": cell array '" + name + "' has " + std::to_string(a->GetNumberOfTuples()) +
                        " values of " + std::to_string(a->GetNumberOfComponents()) + " components, not " +
                        std::to_string(cells) + " of " + std::to_string(components));
        std::vector<float> v(cells * std::size_t(components));
        for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
            for (int k = 0; k < components; ++k)
                v[std::size_t(t) * std::size_t(components) + std::size_t(k)] = float(a->GetComponent(t, k));
        out.fields[name] = std::move(v);
    }
    return out;
}

} // namespace

ImageFields readImageData(const std::filesystem::path& file, const std::vector<std::pair<std::string, int>>& arrays) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw Error(file.string() + ": no such file");
    if (file.extension() == ".pvti") return readWith<vtkXMLPImageDataReader>(file, arrays);
    return readWith<vtkXMLImageDataReader>(file, arrays);
}

} // namespace tabletsim::io

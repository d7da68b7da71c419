/**
 * @class   vtkScribbleSeeds
 * @brief   Rasterises strokes into a seed volume ("Scribble").
 *
 * Input 0 is the reference image: the seed volume is made on its grid. Input 1 ("Strokes") takes
 * one or more vtkPolyData, e.g. drawn with ParaView's Poly Line Source widget on a slice: every
 * line, polyline and vertex is a stroke, drawn with a ball brush of BrushRadius (world units;
 * at least half a voxel), mapped to voxels through the reference's origin, spacing and
 * direction matrix and clipped to the volume first. Strokes are drawn in order (connections in order, cells in order) and
 * later strokes win where they overlap. A stroke's label is Label, unless its polydata has an
 * integer cell array named "Label", which then gives each cell's label. Label 0 erases.
 *
 * If the reference already has a seed array named SeedArrayName, the strokes are drawn on top of
 * a copy of it, so Scribble filters can be chained, one per class; otherwise they start from an
 * empty (all 0) seed volume. Output: the reference with the seed array added or replaced; the
 * input is never modified.
 *
 * On N MPI ranks every rank draws the whole strokes into its piece of the reference, so the
 * pieces make the one seed volume a single process would.
 */

#ifndef vtkScribbleSeeds_h
#define vtkScribbleSeeds_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class SPARSEVRFILTERS_EXPORT vtkScribbleSeeds : public vtkImageAlgorithm
{
public:
  static vtkScribbleSeeds* New();
  vtkTypeMacro(vtkScribbleSeeds, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds a stroke dataset (vtkPolyData) to port 1.
  void AddStrokesConnection(vtkAlgorithmOutput* output) { this->AddInputConnection(1, output); }
  void RemoveAllStrokes() { this->SetInputConnection(1, nullptr); }

  ///@{
  /// Class given to the strokes (0 erases). Default 1.
  vtkSetMacro(Label, int);
  vtkGetMacro(Label, int);
  ///@}

  ///@{
  /// Brush radius in world units (raised to half the smallest voxel spacing). Default 1.
  vtkSetMacro(BrushRadius, double);
  vtkGetMacro(BrushRadius, double);
  ///@}

  ///@{
  /// Name of the seed array read from the reference (when present) and written. Default "Seeds".
  vtkSetStdStringFromCharMacro(SeedArrayName);
  vtkGetCharFromStdStringMacro(SeedArrayName);
  ///@}

protected:
  vtkScribbleSeeds();
  ~vtkScribbleSeeds() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Label = 1;
  double BrushRadius = 1.0;
  std::string SeedArrayName = "Seeds";

private:
  vtkScribbleSeeds(const vtkScribbleSeeds&) = delete;
  void operator=(const vtkScribbleSeeds&) = delete;
};

#endif

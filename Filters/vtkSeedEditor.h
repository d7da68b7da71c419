/**
 * @class   vtkSeedEditor
 * @brief   Painted strokes to a seed volume ("Seed Editor").
 *
 * Input 0 is the volume: its grid (extent, origin, spacing, direction matrix) is the seed
 * volume's (strokes are mapped to voxels through all of them), and its Scalars array is what
 * region grows compare. The optional input 1 ("Seeds") is a seed volume on the same grid to
 * start from (another Seed Editor, Seeds From Labels, a label volume read from disk); a seed
 * volume on another grid or with negative values is refused. Output: image data on the
 * volume's grid with one int point array, SeedArrayName (default "Seeds": 0 = not labeled,
 * 1..L = classes), and field data LabelNames (ClassNames), ClassColors (RGB per class),
 * SeedsPerClass (seed voxels of classes 1..L in the output's extent) and SeededClasses (how
 * many classes have seeds). The inputs are never modified. Painted without a Seeds input, the
 * seeds are zero outside the box the strokes changed: the counts and the array's range are read
 * from that box only, and the array carries it (vtkSparseVRKeys::LABELED_EXTENT) for the Forest
 * Classifier to look for the seeds there.
 *
 * Every edit is a property, so undo, state files and scripts replay it: ClassNames (class k+1 is
 * the k-th name), ClassColors (3 values per class; classes without one get the Probabilistic
 * Volume's default colour) and Strokes, the flat list read by sparsevr::seeds::parseStrokes
 * (layout in Kernels/seeds/PaintStrokes.h). A malformed stroke, a stroke outside the volume or
 * a stroke of a class without a name is reported in one error naming each stroke's index
 * (counted from 0); the valid strokes still apply.
 *
 * Pieces: brush and erase strokes are in world coordinates, so any requested extent is painted
 * on its own. A region grow is a whole-volume operation (a flood fill, and the tolerance is in
 * units of the whole volume's standard deviation), so when the list holds one, the whole extent
 * is requested from both inputs, painted, and the requested extent cut from it.
 */

#ifndef vtkSeedEditor_h
#define vtkSeedEditor_h

#include "SparseVRFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>
#include <vector>

class SPARSEVRFILTERS_EXPORT vtkSeedEditor : public vtkImageAlgorithm
{
public:
  static vtkSeedEditor* New();
  vtkTypeMacro(vtkSeedEditor, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Class names: class k+1 is the k-th name.
  void AddClassName(const char* name);
  void ClearClassNames();
  int GetNumberOfClassNames() const { return static_cast<int>(this->ClassNames.size()); }
  const char* GetClassNameAt(int i) const;
  ///@}

  ///@{
  /// Class colours, 3 values (RGB in [0, 1]) per class in class order.
  void SetNumberOfClassColorValues(int n);
  void SetClassColorValue(int i, double value);
  int GetNumberOfClassColorValues() const { return static_cast<int>(this->ClassColors.size()); }
  double GetClassColorValue(int i) const;
  ///@}

  ///@{
  /// The strokes as one flat list (see the class documentation for its layout).
  void SetNumberOfStrokeValues(int n);
  void SetStrokeValue(int i, double value);
  int GetNumberOfStrokeValues() const { return static_cast<int>(this->Strokes.size()); }
  double GetStrokeValue(int i) const;
  ///@}

  ///@{
  /// Point array region grows compare (one component). Empty: the active point scalars.
  /// Default "Intensity".
  vtkSetStdStringFromCharMacro(ScalarsName);
  vtkGetCharFromStdStringMacro(ScalarsName);
  ///@}

  ///@{
  /// Name of the seed array read from the Seeds input and written. Default "Seeds".
  vtkSetStdStringFromCharMacro(SeedArrayName);
  vtkGetCharFromStdStringMacro(SeedArrayName);
  ///@}

  /// The Input's direction matrix (3 × 3, row-major) as of the last RequestData; the identity
  /// before one. The InputDirection information property: ParaView 5.11's data information
  /// carries no direction matrix, and the GUI's painting panel, which picks strokes on world-axis
  /// planes, must refuse an oblique volume instead of painting the wrong voxels.
  vtkGetVectorMacro(InputDirection, double, 9);

protected:
  vtkSeedEditor();
  ~vtkSeedEditor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<std::string> ClassNames;
  std::vector<double> ClassColors;
  std::vector<double> Strokes;
  std::string ScalarsName; // empty: the active point scalars
  std::string SeedArrayName = "Seeds";
  double InputDirection[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };

private:
  vtkSeedEditor(const vtkSeedEditor&) = delete;
  void operator=(const vtkSeedEditor&) = delete;

  bool NeedsWholeExtent() const;
};

#endif

#ifndef vtkDefaultFeaturesPlan_h
#define vtkDefaultFeaturesPlan_h
/**
 * @class vtkDefaultFeaturesPlan
 * @brief Which of the default features (Filter Bank Features, Hierarchical CSC Features, each
 * with its defaults) a volume of a given extent can have on this process, and in which order.
 *
 * The painting panel's Classify builds the default features. Hierarchical CSC Features codes the
 * whole volume, and Filter Bank Features below it is asked for the whole volume too, so on a
 * volume too large for either the pipeline was refused at its first filter (512^3: "needs about
 * 28.02 GiB"). This object answers on the server, where the memory is, from the filters' own
 * estimates (csc/CodingPlan, features::estimateFilterBankMemory) and the memory available
 * (SPARSEVR_MEMORY_LIMIT, the cgroup, MemAvailable):
 * - BankThenCSC: both fit whole, one after the other (the order Classify always used);
 * - CSCThenBank: CSC codes the whole volume in memory, but the bank's arrays of the whole volume
 *   do not fit beside its features: the bank comes after CSC, where the Forest Classifier asks it
 *   for z-slabs (the classification is the same bit for bit: the forest orders its features by
 *   name);
 * - BankAlone: CSC cannot code the volume whole in memory (it would code it in blocks, many
 *   times slower, or refuse): the bank alone, streamed by the forest when it does not fit whole.
 * Notice says what was chosen and why, with the sizes, for any choice but BankThenCSC.
 */

#include "SparseVRFiltersModule.h"
#include "vtkObject.h"

#include <string>

class SPARSEVRFILTERS_EXPORT vtkDefaultFeaturesPlan : public vtkObject
{
public:
  static vtkDefaultFeaturesPlan* New();
  vtkTypeMacro(vtkDefaultFeaturesPlan, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Order
  {
    BANK_THEN_CSC = 0,
    CSC_THEN_BANK = 1,
    BANK_ALONE = 2
  };

  /// The volume's whole extent and the VTK type of its scalars (VTK_FLOAT needs no copy).
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  vtkSetMacro(ScalarType, int);
  vtkGetMacro(ScalarType, int);

  /// Makes the choice for the current extent and type and the memory available now; the
  /// getters below return that choice, so that the three agree (the memory changes between
  /// calls).
  void Plan();

  /// The choice Plan() made.
  int GetOrder();
  /// Whether the features the forest reads (the last features filter, with everything above it)
  /// fit whole, so that Classify computes them at once (with its progress bar and abort). When
  /// not, Classify computes CSC's whole-volume coding alone (CSCThenBank) or nothing (BankAlone),
  /// and the forest streams the bank.
  int GetComputeAtClassify();
  /// Empty for BankThenCSC; else the choice, why, and what it costs.
  const char* GetNotice();

protected:
  vtkDefaultFeaturesPlan() = default;
  ~vtkDefaultFeaturesPlan() override = default;

private:
  vtkDefaultFeaturesPlan(const vtkDefaultFeaturesPlan&) = delete;
  void operator=(const vtkDefaultFeaturesPlan&) = delete;

  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int ScalarType = 10; // VTK_FLOAT
  int PlannedOrder = BANK_THEN_CSC;
  int PlannedComputeAtClassify = 1;
  std::string PlannedNotice;
};

#endif

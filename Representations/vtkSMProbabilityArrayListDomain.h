/**
 * @class   vtkSMProbabilityArrayListDomain
 * @brief   The class-probability point arrays of the input (names starting with "Probability_").
 *
 * An array-list domain that offers only the arrays the Probabilistic Volume can compose and
 * whose default is all of them, so every class shows until the user unchecks it.
 */

#ifndef vtkSMProbabilityArrayListDomain_h
#define vtkSMProbabilityArrayListDomain_h

#include "SparseVRRepresentationsModule.h"
#include "vtkSMArrayListDomain.h"

class SPARSEVRREPRESENTATIONS_EXPORT vtkSMProbabilityArrayListDomain : public vtkSMArrayListDomain
{
public:
  static vtkSMProbabilityArrayListDomain* New();
  vtkTypeMacro(vtkSMProbabilityArrayListDomain, vtkSMArrayListDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Selects every array of the domain.
  int SetDefaultValues(vtkSMProperty* property, bool use_unchecked_values) override;

  static const char* Prefix() { return "Probability_"; }

protected:
  vtkSMProbabilityArrayListDomain();
  ~vtkSMProbabilityArrayListDomain() override;

  bool IsFilteredArray(vtkPVDataInformation* info, int association, const char* arrayName) override;

private:
  vtkSMProbabilityArrayListDomain(const vtkSMProbabilityArrayListDomain&) = delete;
  void operator=(const vtkSMProbabilityArrayListDomain&) = delete;
};

#endif

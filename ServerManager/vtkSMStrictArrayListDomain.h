/**
 * @class   vtkSMStrictArrayListDomain
 * @brief   An array list whose default is the array the XML names, present or not.
 *
 * ParaView's ArrayListDomain picks, when the XML default array is missing from the input, the
 * input's active scalars or its first array: a filter of "Intensity" would then silently filter
 * "TrueLabel" or "Seeds" of a volume that lacks an "Intensity" array. This domain lists the same
 * arrays, but its default is always the XML's default_values (shown as "Intensity (?)" in the
 * GUI when the input lacks it), so the filter reports the missing array, naming those present,
 * instead of computing something else. Without a default value the property stays as it is.
 *
 * XML: `<StrictArrayListDomain name="array_list" input_domain_name="...">` in place of
 * `<ArrayListDomain>`, with the same attributes and required properties.
 */

#ifndef vtkSMStrictArrayListDomain_h
#define vtkSMStrictArrayListDomain_h

#include "SparseVRServerManagerModule.h"
#include "vtkSMArrayListDomain.h"

class SPARSEVRSERVERMANAGER_EXPORT vtkSMStrictArrayListDomain : public vtkSMArrayListDomain
{
public:
  static vtkSMStrictArrayListDomain* New();
  vtkTypeMacro(vtkSMStrictArrayListDomain, vtkSMArrayListDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Sets the property to its XML default value, whether or not the input has that array.
  int SetDefaultValues(vtkSMProperty* property, bool use_unchecked_values) override;

protected:
  vtkSMStrictArrayListDomain();
  ~vtkSMStrictArrayListDomain() override;

private:
  vtkSMStrictArrayListDomain(const vtkSMStrictArrayListDomain&) = delete;
  void operator=(const vtkSMStrictArrayListDomain&) = delete;
};

#endif

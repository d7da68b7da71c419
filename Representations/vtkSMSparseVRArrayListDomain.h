/**
 * @class   vtkSMSparseVRArrayListDomain
 * @brief   Array list of a SparseVR filter property that picks one array by name; its default is
 *          never an array the user did not ask for.
 *
 * ParaView's ArrayListDomain replaces a default that is not in the domain (say a 3-component
 * or cell-data Intensity) with the first array that fits, which on a synthetic scene is
 * TrueLabel: CSC features would silently code the ground truth. This domain keeps the XML
 * default whenever the input has an array of that name in any form (the filter then says why it
 * does not fit), and otherwise:
 * - `role="data"` (the default): the active point scalars or the first one-component point array
 *   that is not a label, seed, truth or classifier array (sparsevr::isAnswerArrayName); when there
 *   is none, the XML default stays, and the filter names the arrays present;
 * - `role="labels"`: the XML default stays; the filter says it is missing and lists the arrays.
 * XML: `<SparseVRArrayListDomain name="array_list" input_domain_name="..." role="data">`.
 */

#ifndef vtkSMSparseVRArrayListDomain_h
#define vtkSMSparseVRArrayListDomain_h

#include "SparseVRRepresentationsModule.h"
#include "vtkSMArrayListDomain.h"

class SPARSEVRREPRESENTATIONS_EXPORT vtkSMSparseVRArrayListDomain : public vtkSMArrayListDomain
{
public:
  static vtkSMSparseVRArrayListDomain* New();
  vtkTypeMacro(vtkSMSparseVRArrayListDomain, vtkSMArrayListDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int SetDefaultValues(vtkSMProperty* property, bool use_unchecked_values) override;

  /// True when the array list holds label-like arrays only (role="labels").
  vtkGetMacro(LabelRole, bool);

protected:
  vtkSMSparseVRArrayListDomain();
  ~vtkSMSparseVRArrayListDomain() override;

  int ReadXMLAttributes(vtkSMProperty* prop, vtkPVXMLElement* element) override;

private:
  bool LabelRole = false;

  vtkSMSparseVRArrayListDomain(const vtkSMSparseVRArrayListDomain&) = delete;
  void operator=(const vtkSMSparseVRArrayListDomain&) = delete;
};

#endif

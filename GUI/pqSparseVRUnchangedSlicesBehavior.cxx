#include "pqSparseVRUnchangedSlicesBehavior.h"

#include "pqSparseVRObserver.h"
#include "pqSparseVRSliceOverlay.h"

#include "pqApplicationCore.h"
#include "pqServerManagerModel.h"
#include "pqView.h"
#include "vtkGeometrySliceRepresentation.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkView.h"
#include "vtkWeakPointer.h"

#include <utility>
#include <vector>

struct pqSparseVRUnchangedSlicesBehavior::Internals
{
  bool Started = false;
  vtkSmartPointer<pqSparseVRObserver> Observer;
  // the watched views' proxies and their observers' tags (a proxy deleted takes its observer)
  std::vector<std::pair<vtkWeakPointer<vtkSMViewProxy>, unsigned long>> Views;
};

pqSparseVRUnchangedSlicesBehavior::pqSparseVRUnchangedSlicesBehavior(QObject* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
}

pqSparseVRUnchangedSlicesBehavior::~pqSparseVRUnchangedSlicesBehavior()
{
  this->shutdown();
}

void pqSparseVRUnchangedSlicesBehavior::markSlicesCurrent(pqView* view)
{
  vtkSMViewProxy* proxy = view ? view->getViewProxy() : nullptr;
  auto vtkview = proxy ? vtkView::SafeDownCast(proxy->GetClientSideObject()) : nullptr;
  if (!vtkview || !pqSparseVRSliceOverlay::isOrthographicSliceView(proxy))
  {
    return;
  }
  // the view holds each display's slice representations itself (the composite adds them)
  for (int i = 0; i < vtkview->GetNumberOfRepresentations(); ++i)
  {
    if (auto slices = vtkGeometrySliceRepresentation::SafeDownCast(vtkview->GetRepresentation(i)))
    {
      slices->Modified();
    }
  }
}

void pqSparseVRUnchangedSlicesBehavior::startup()
{
  Internals& d = *this->Internal;
  if (d.Started)
  {
    return;
  }
  d.Started = true;
  d.Observer = vtkSmartPointer<pqSparseVRObserver>::New();
  d.Observer->SetCallback([this](vtkObject* caller, unsigned long, vtkCommand*) {
    auto model = pqApplicationCore::instance()->getServerManagerModel();
    markSlicesCurrent(model->findItem<pqView*>(vtkSMViewProxy::SafeDownCast(caller)));
  });
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::viewAdded, this, &pqSparseVRUnchangedSlicesBehavior::watch);
  for (pqView* view : model->findItems<pqView*>())
  {
    this->watch(view);
  }
}

void pqSparseVRUnchangedSlicesBehavior::shutdown()
{
  Internals& d = *this->Internal;
  if (!d.Started)
  {
    return;
  }
  d.Started = false;
  QObject::disconnect(pqApplicationCore::instance()->getServerManagerModel(), nullptr, this, nullptr);
  for (auto& view : d.Views)
  {
    if (view.first)
    {
      view.first->RemoveObserver(view.second);
    }
  }
  d.Views.clear();
}

void pqSparseVRUnchangedSlicesBehavior::watch(pqView* view)
{
  Internals& d = *this->Internal;
  vtkSMViewProxy* proxy = view ? view->getViewProxy() : nullptr;
  if (!proxy || !pqSparseVRSliceOverlay::isOrthographicSliceView(proxy))
  {
    return;
  }
  // StillRender and InteractiveRender fire it before the view's update
  d.Views.emplace_back(proxy, proxy->AddObserver(vtkCommand::StartEvent, d.Observer));
}

#include "pqSparseVRPipelineBuilder.h"

#include "pqSparseVRClassColors.h"
#include "pqSparseVRSliceOverlay.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineFilter.h"
#include "pqPipelineSource.h"
#include "pqRenderView.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "vtkDataSetAttributes.h"
#include "vtkNew.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkPVDataSetAttributesInformation.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMPropertyLink.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTrace.h"
#include "vtkSMTransferFunctionProxy.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <QMap>

#include <array>

#include <cstring>

namespace
{
// What Apply does to a new filter, without showing it: its properties go to the server and the
// Properties panel no longer asks for Apply.
void applyWithoutShowing(pqPipelineSource* source)
{
  source->getProxy()->UpdateVTKObjects();
  source->setModifiedState(pqProxy::UNMODIFIED);
}

pqPipelineSource* createFilter(const char* name, const QMap<QString, QList<pqOutputPort*>>& inputs)
{
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqServer* server = inputs.first().first()->getServer();
  return builder->createFilter("filters", name, inputs, server);
}

// Keeps a representation property of `b` equal to that of `a`, both ways (saved in state files).
void linkProperty(vtkSMProxy* a, vtkSMProxy* b, const char* property)
{
  vtkNew<vtkSMPropertyLink> link;
  link->AddLinkedProperty(a, property, vtkSMLink::INPUT);
  link->AddLinkedProperty(b, property, vtkSMLink::OUTPUT);
  link->AddLinkedProperty(b, property, vtkSMLink::INPUT);
  link->AddLinkedProperty(a, property, vtkSMLink::OUTPUT);
  const std::string name = "SparseVRSeedsOverlay" + std::to_string(b->GetGlobalID()) + property;
  a->GetSessionProxyManager()->RegisterLink(name.c_str(), link);
}

pqRenderView* activeRenderView(pqServer* server)
{
  if (auto view = qobject_cast<pqRenderView*>(pqActiveObjects::instance().activeView()))
  {
    if (std::strcmp(view->getProxy()->GetXMLName(), "RenderView") == 0)
    {
      return view;
    }
  }
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  auto view = qobject_cast<pqRenderView*>(builder->createView("RenderView", server));
  if (view)
  {
    vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
    controller->AssignViewToLayout(view->getViewProxy());
  }
  return view;
}

// A render view beside `view` (its layout cell split in two), for the classification.
pqRenderView* viewBeside(pqRenderView* view)
{
  vtkSMViewProxy* viewProxy = view->getViewProxy();
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(viewProxy);
  int cell = -1;
  if (layout)
  {
    const int location = layout->GetViewLocation(viewProxy);
    const int first = location >= 0 ? layout->SplitHorizontal(location, 0.5) : -1;
    cell = first >= 0 ? first + 1 : -1;
  }
  vtkSMSessionProxyManager* pxm = viewProxy->GetSessionProxyManager();
  vtkSmartPointer<vtkSMProxy> created;
  created.TakeReference(pxm->NewProxy("views", "RenderView"));
  auto newView = vtkSMViewProxy::SafeDownCast(created);
  if (!newView)
  {
    return nullptr;
  }
  controller->InitializeProxy(newView);
  controller->RegisterViewProxy(newView);
  if (layout && cell >= 0)
  {
    layout->AssignView(cell, newView);
  }
  else
  {
    controller->AssignViewToLayout(newView, layout);
  }
  return pqApplicationCore::instance()->getServerManagerModel()->findItem<pqRenderView*>(newView);
}

// The volume as a grey slice across the middle of z, seen from +z, 2D interaction.
vtkSMProxy* showSliceToPaintOn(pqOutputPort* volume, pqRenderView* view)
{
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* repr = controller->Show(volume->getSourceProxy(), volume->getPortNumber(), view->getViewProxy());
  if (!repr)
  {
    return nullptr;
  }
  vtkSMRepresentationProxy::SetRepresentationType(repr, "Slice");
  vtkPVDataInformation* info = volume->getDataInformation();
  const int* e = info->GetExtent();
  vtkSMPropertyHelper(repr, "SliceMode").Set(5); // XY plane
  vtkSMPropertyHelper(repr, "Slice").Set((e[5] - e[4]) / 2);
  if (vtkSMProxy* lut = vtkSMPropertyHelper(repr, "LookupTable", true).GetAsProxy())
  {
    vtkSMTransferFunctionProxy::ApplyPreset(lut, "Grayscale", true);
    lut->UpdateVTKObjects();
  }
  repr->UpdateVTKObjects();
  vtkSMProxy* viewProxy = view->getProxy();
  vtkSMPropertyHelper(viewProxy, "InteractionMode").Set(1); // 2D: parallel projection, no rotation
  const double* b = info->GetBounds();
  const double center[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double position[3] = { center[0], center[1], center[2] + 10.0 * (1.0 + b[5] - b[4]) };
  const double up[3] = { 0.0, 1.0, 0.0 };
  vtkSMPropertyHelper(viewProxy, "CameraFocalPoint").Set(center, 3);
  vtkSMPropertyHelper(viewProxy, "CameraPosition").Set(position, 3);
  vtkSMPropertyHelper(viewProxy, "CameraViewUp").Set(up, 3);
  viewProxy->UpdateVTKObjects();
  view->resetCamera();
  return repr;
}
} // namespace

bool pqSparseVRPipelineBuilder::isSeedEditor(pqPipelineSource* source)
{
  return source && std::strcmp(source->getProxy()->GetXMLName(), "SeedEditor") == 0;
}

QList<pqPipelineSource*> pqSparseVRPipelineBuilder::classifiersOf(pqPipelineSource* editor)
{
  QList<pqPipelineSource*> forests;
  if (!editor)
  {
    return forests;
  }
  for (pqPipelineSource* consumer : editor->getAllConsumers())
  {
    auto filter = qobject_cast<pqPipelineFilter*>(consumer);
    if (filter && std::strcmp(filter->getProxy()->GetXMLName(), "ForestClassifier") == 0)
    {
      for (pqOutputPort* seeds : filter->getInputs("Seeds"))
      {
        if (seeds->getSource() == editor && !forests.contains(filter))
        {
          forests << filter;
        }
      }
    }
  }
  return forests;
}

namespace
{
// The server's answer (vtkDefaultFeaturesPlan) for the volume `port` delivers: its extent and
// the type of its scalars (the array CSC and the bank read), from the data information
vtkSmartPointer<vtkSMProxy> defaultFeaturesPlan(pqOutputPort* port)
{
  vtkSMSessionProxyManager* pxm = port->getServer()->proxyManager();
  vtkSmartPointer<vtkSMProxy> plan;
  plan.TakeReference(pxm->NewProxy("misc", "DefaultFeaturesPlan"));
  if (!plan)
  {
    return plan;
  }
  vtkPVDataInformation* info = port->getDataInformation();
  vtkPVDataSetAttributesInformation* points = info->GetPointDataInformation();
  vtkPVArrayInformation* scalars = points->GetAttributeInformation(vtkDataSetAttributes::SCALARS);
  if (!scalars && points->GetNumberOfArrays() > 0)
  {
    scalars = points->GetArrayInformation(0);
  }
  vtkSMPropertyHelper(plan, "WholeExtent").Set(info->GetExtent(), 6);
  vtkSMPropertyHelper(plan, "ScalarType").Set(scalars ? scalars->GetDataType() : VTK_FLOAT);
  plan->UpdateVTKObjects();
  plan->InvokeCommand("Plan");
  plan->UpdatePropertyInformation();
  return plan;
}
} // namespace

pqSparseVRPipelineBuilder::DefaultFeatures pqSparseVRPipelineBuilder::createDefaultFeatures(pqPipelineSource* volume, int port)
{
  // The product's default features: the filter bank, then hierarchical CSC on the same volume
  // (each passes its input's arrays through, so the forest sees both); nothing else in the GUI
  // names the features. CSC codes the whole volume and asks its input whole, so a bank above it
  // that does not fit whole refused the volume (512^3: "needs about 28.02 GiB"): the server's
  // plan puts CSC first then, or leaves it out when it cannot code the volume whole in memory.
  DefaultFeatures features;
  vtkSmartPointer<vtkSMProxy> plan = defaultFeaturesPlan(volume->getOutputPort(port));
  const int order = plan ? vtkSMPropertyHelper(plan, "Order").GetAsInt() : 0;
  const bool computeAll = plan ? vtkSMPropertyHelper(plan, "ComputeAtClassify").GetAsInt() != 0 : true;
  features.Notice = plan ? QString::fromUtf8(vtkSMPropertyHelper(plan, "Notice").GetAsString()) : QString();
  const QStringList names = order == 1 ? QStringList{ "HierarchicalCSCFeatures", "FilterBankFeatures" }
    : order == 2                       ? QStringList{ "FilterBankFeatures" }
                                       : QStringList{ "FilterBankFeatures", "HierarchicalCSCFeatures" };
  pqOutputPort* input = volume->getOutputPort(port);
  pqPipelineSource* first = nullptr;
  for (int f = 0; f < names.size(); ++f)
  {
    QMap<QString, QList<pqOutputPort*>> inputs;
    inputs["Input"] << input;
    pqPipelineSource* filter = createFilter(names[f].toUtf8().constData(), inputs);
    if (!filter)
    {
      return DefaultFeatures();
    }
    first = first ? first : filter;
    features.Last = filter;
    if (f + 1 < names.size())
    {
      // applied, not shown: left "not applied", Apply stayed green after Classify and, pressed,
      // showed the bank as a new filter in place of its input, the grey slice painted on
      applyWithoutShowing(filter);
    }
    input = filter->getOutputPort(0);
  }
  features.ComputeAtClassify = computeAll ? features.Last : order == 1 ? first : nullptr;
  return features;
}

pqSparseVRPipelineBuilder::Pipeline pqSparseVRPipelineBuilder::classify(
  pqOutputPort* volume, pqSparseVRSliceOverlay* overlay, QString& error)
{
  Pipeline pipeline;
  if (volume && volume->getSource()->modifiedState() == pqProxy::UNINITIALIZED)
  {
    // a reader not applied yet has no data, only a type: say what to do, not what is missing
    error = QObject::tr("Press Apply first: %1 has no data until it is applied. Then press Classify.")
              .arg(volume->getSource()->getSMName());
    return pipeline;
  }
  vtkPVDataInformation* info = volume ? volume->getDataInformation() : nullptr;
  const char* type = info ? info->GetDataSetTypeAsString() : nullptr;
  if (!type || std::strcmp(type, "vtkImageData") != 0 || info->GetNumberOfPoints() == 0)
  {
    error = QObject::tr("Classify needs a volume (image data) as the active source; %1 is %2.")
              .arg(volume ? volume->getSource()->getSMName() : QObject::tr("nothing"))
              .arg(type ? type : QObject::tr("empty"));
    return pipeline;
  }
  if (info->GetPointDataInformation()->GetNumberOfArrays() == 0)
  {
    error = QObject::tr("%1 has no point array to classify.").arg(volume->getSource()->getSMName());
    return pipeline;
  }

  pqScopedUndoSet undo(QObject::tr("Classify"));
  pipeline.Volume = volume->getSource();
  pipeline.Port = volume->getPortNumber();
  const DefaultFeatures features = createDefaultFeatures(pipeline.Volume, pipeline.Port);
  pipeline.Features = features.Last;
  pipeline.FeaturesNotice = features.Notice;

  QMap<QString, QList<pqOutputPort*>> editorInputs;
  editorInputs["Input"] << volume;
  pipeline.Editor = createFilter("SeedEditor", editorInputs);

  QMap<QString, QList<pqOutputPort*>> forestInputs;
  forestInputs["Input"] << pipeline.Features->getOutputPort(0);
  forestInputs["Seeds"] << pipeline.Editor->getOutputPort(0);
  pipeline.Forest = createFilter("ForestClassifier", forestInputs);
  if (!pipeline.Features || !pipeline.Editor || !pipeline.Forest)
  {
    error = QObject::tr("Classify could not create its filters: is the SparseVR plugin loaded on the server too?");
    return Pipeline();
  }
  // Live painting re-trains and predicts the whole volume after every stroke; prediction time
  // grows with the trees. 30 trees keep a stroke's update within half a second at 64^3 (the
  // forest's default, 100, is for a final classification: raise it in the Properties panel).
  // Set as an Apply would, traced, so that a Python trace replays them.
  {
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", pipeline.Forest->getProxy());
    vtkSMPropertyHelper(pipeline.Forest->getProxy(), "NumberOfTrees").Set(pqSparseVRPipelineBuilder::LivePaintingTrees);
  }
  vtkSMProxy* editor = pipeline.Editor->getProxy();
  const QStringList names = pqSparseVRClassColors::names(editor);
  QList<QColor> colors;
  for (int c = 0; c < names.size(); ++c)
  {
    colors << pqSparseVRClassColors::defaultColor(names, c);
  }
  const std::vector<double> values = pqSparseVRClassColors::colorValues(colors);
  {
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", editor);
    vtkSMPropertyHelper(editor, "ClassColors").Set(values.data(), static_cast<unsigned int>(values.size()));
  }
  for (pqPipelineSource* s : { pipeline.Features.data(), pipeline.Editor.data(), pipeline.Forest.data() })
  {
    applyWithoutShowing(s);
  }

  pipeline.PaintView = activeRenderView(volume->getServer());
  if (!pipeline.PaintView)
  {
    error = QObject::tr("Classify found no render view to paint in.");
    return pipeline;
  }
  vtkSMProxy* slice = showSliceToPaintOn(volume, pipeline.PaintView);
  if (overlay)
  {
    // shown before the seeds, so that the seeds are drawn over the prediction
    overlay->create(pipeline.Forest, slice, pipeline.PaintView);
    pqSparseVRClassColors::configureClassLookupTable(
      pipeline.Forest->getServer()->proxyManager(), pqSparseVRClassColors::PredictedClassArray, names, colors);
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMProxy* seeds = controller->Show(pipeline.Editor->getSourceProxy(), 0, pipeline.PaintView->getViewProxy());
  if (slice && seeds)
  {
    vtkSMRepresentationProxy::SetRepresentationType(seeds, "Slice");
    vtkSMPropertyHelper(seeds, "SliceMode").Set(vtkSMPropertyHelper(slice, "SliceMode").GetAsInt());
    vtkSMPropertyHelper(seeds, "Slice").Set(vtkSMPropertyHelper(slice, "Slice").GetAsInt());
    pqSparseVRClassColors::showSeedsAsOverlay(seeds, names, colors);
    linkProperty(slice, seeds, "Slice");
    linkProperty(slice, seeds, "SliceMode");
  }
  pipeline.ClassificationView = viewBeside(pipeline.PaintView);
  pqActiveObjects::instance().setActiveView(pipeline.PaintView);
  pqActiveObjects::instance().setActiveSource(pipeline.Editor);
  pipeline.PaintView->render();

  // the features now (progress bar, abortable), so that strokes only train and predict; those
  // that do not fit whole are streamed by the forest's first classification instead
  if (features.ComputeAtClassify)
  {
    features.ComputeAtClassify->updatePipeline();
  }
  // The forest was made before the features existed, so its Feature Arrays list (the features'
  // arrays) was empty: every feature was used, but the Properties panel showed every box
  // unchecked. Now that the list is known, its default: all of them. (Not known when the bank
  // is streamed: the list stays empty, which also means all of them.)
  vtkSMProxy* forest = pipeline.Forest->getProxy();
  vtkSMProperty* arrays = features.ComputeAtClassify == features.Last ? forest->GetProperty("FeatureArrays") : nullptr;
  if (arrays)
  {
    arrays->ResetToDomainDefaults();
    forest->UpdateVTKObjects();
    pipeline.Forest->setModifiedState(pqProxy::UNMODIFIED);
  }
  return pipeline;
}

pqDataRepresentation* pqSparseVRPipelineBuilder::showClassification(pqPipelineSource* forest, pqRenderView* view)
{
  if (!forest || !view)
  {
    return nullptr;
  }
  pqDataRepresentation* repr = forest->getOutputPort(0)->getRepresentation(view);
  if (repr)
  {
    repr->setVisible(true);
  }
  else if (!(repr = showProbabilisticVolume(forest, 0, view, true)))
  {
    return nullptr;
  }
  // seen from above the painted slices and a little aside, so that depth reads
  vtkSMRenderViewProxy* viewProxy = view->getRenderViewProxy();
  vtkSMPropertyHelper(viewProxy, "CameraPosition").Set(std::array<double, 3>{ 0.6, -1.0, 1.6 }.data(), 3);
  vtkSMPropertyHelper(viewProxy, "CameraFocalPoint").Set(std::array<double, 3>{ 0.0, 0.0, 0.0 }.data(), 3);
  vtkSMPropertyHelper(viewProxy, "CameraViewUp").Set(std::array<double, 3>{ 0.0, 1.0, 0.0 }.data(), 3);
  viewProxy->UpdateVTKObjects();
  // to the volume's bounds (the seeds', on the same grid and computed already): the view's own
  // reset updates its representations first, which predicted the whole volume here
  auto filter = qobject_cast<pqPipelineFilter*>(forest);
  pqOutputPort* seeds = filter ? filter->getInput("Seeds", 0) : nullptr;
  vtkPVDataInformation* info = seeds ? seeds->getDataInformation() : nullptr;
  if (info && info->GetNumberOfPoints() > 0)
  {
    double bounds[6];
    info->GetBounds(bounds);
    viewProxy->ResetCamera(bounds);
  }
  else
  {
    view->resetCamera();
  }
  return repr;
}

pqDataRepresentation* pqSparseVRPipelineBuilder::showProbabilisticVolume(
  pqPipelineSource* source, int port, pqView* view, bool visible)
{
  vtkSMViewProxy* viewProxy = view->getViewProxy();
  vtkSmartPointer<vtkSMProxy> proxy;
  proxy.TakeReference(viewProxy->CreateDefaultRepresentation(source->getSourceProxy(), port));
  if (!proxy)
  {
    return nullptr;
  }
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  controller->PreInitializeProxy(proxy);
  vtkSMPropertyHelper(proxy, "Input").Set(source->getSourceProxy(), port);
  vtkSMPropertyHelper(proxy, "Visibility").Set(visible ? 1 : 0);
  controller->PostInitializeProxy(proxy);
  controller->RegisterRepresentationProxy(proxy);
  vtkSMPropertyHelper(viewProxy, "Representations").Add(proxy);
  viewProxy->UpdateVTKObjects();
  if (!vtkSMRepresentationProxy::SetRepresentationType(proxy, "Probabilistic Volume"))
  {
    return nullptr;
  }
  proxy->UpdateVTKObjects();
  return source->getOutputPort(port)->getRepresentation(view);
}

<ServerManagerConfiguration>
  <ProxyGroup name="misc">
    <Proxy name="DefaultFeaturesPlan" class="vtkDefaultFeaturesPlan" label="Default Features Plan">
      <Documentation
        short_help="Which default features a volume can have here, and in which order.">
        Asked by the painting panel's Classify, on the server, where the memory is: from
        Hierarchical CSC Features' coding plan and Filter Bank Features' estimate (each with its
        defaults) for a volume of this extent and scalar type, and the memory available. Order 0:
        the bank, then CSC (both fit whole); 1: CSC, then the bank (CSC codes the volume whole,
        the bank's arrays do not fit beside its features, so the Forest Classifier asks the bank
        for z-slabs); 2: the bank alone (CSC cannot code the volume whole in memory). Notice says
        why, with the sizes, for orders 1 and 2.
      </Documentation>
      <IntVectorProperty name="WholeExtent" command="SetWholeExtent" number_of_elements="6"
                         default_values="0 -1 0 -1 0 -1">
        <Documentation>The volume's whole extent.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScalarType" command="SetScalarType" number_of_elements="1" default_values="10">
        <Documentation>The VTK type of the volume's scalars (10, float, needs no float copy).</Documentation>
      </IntVectorProperty>
      <Property name="Plan" command="Plan">
        <Documentation>Makes the choice (invoke it after setting WholeExtent and ScalarType, then update the information properties): from the memory available at that moment, so that Order, ComputeAtClassify and Notice agree.</Documentation>
      </Property>
      <IntVectorProperty name="Order" command="GetOrder" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>0 bank then CSC, 1 CSC then bank, 2 bank alone.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeAtClassify" command="GetComputeAtClassify" information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Whether the features the forest reads fit whole, so that Classify computes them at once.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Notice" command="GetNotice" information_only="1">
        <SimpleStringInformationHelper />
        <Documentation>The choice and why, empty for order 0.</Documentation>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>

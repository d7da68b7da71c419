<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="IntensityFeatures"
                 class="vtkIntensityFeatures"
                 label="Intensity Features">
      <Documentation
        short_help="The paper's intensity-based baseline features for the Forest Classifier."
        long_help="Per-voxel features from intensity alone (Tzeng11 or Kniss3), the baselines the paper compares its CSC features with.">
        Computes per-voxel features from one scalar array, marked as SparseVR features so the
        Forest Classifier uses them by default. Method Tzeng11 (Tzeng et al., used with a random
        forest by Soundararajan and Schultz) gives 11 features: Tzeng11_Intensity,
        Tzeng11_GradientMagnitude, the six face-neighbour intensities Tzeng11_NeighborXMinus ...
        Tzeng11_NeighborZPlus (at the volume's border the missing neighbour is the voxel itself)
        and Position_X, Position_Y, Position_Z (the voxel index normalised to [0, 1] over the whole
        volume, as Hierarchical CSC Features names them). Method Kniss3 (the axes of Kniss et al.'s
        3D transfer function) gives Kniss3_Intensity, Kniss3_GradientMagnitude and
        Kniss3_SecondDerivative (the second derivative along the gradient direction, 0 where the
        gradient vanishes). Derivatives are finite differences in world units, central inside and
        second-order one-sided at the border, in double; a feature beyond float's range (values
        near 1e30 on a spacing of 1e-10) is refused, naming it, the intensities' largest magnitude
        and a factor that fits. The filter
        computes only the requested extent (an Extract Subset of one slice, an MPI rank's piece)
        from it and two ghost layers; field data IntensityFeaturesComputedVoxels and
        IntensityFeaturesReadVoxels count the voxels it computed and read. Feed the output to the Forest Classifier to compare
        these features with CSC features on the same seeds.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>Image data with a scalar point array (e.g. a Synthetic Scene's Intensity).</Documentation>
      </InputProperty>
      <StringVectorProperty name="IntensityArray"
                            label="Intensity Array"
                            command="SetIntensityArrayName"
                            number_of_elements="1"
                            default_values="">
        <SparseVRArrayListDomain name="array_list" role="data" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The one-component point array the features are computed from. By default the input's
          active point scalars, or else its first one-component point array that is not a label,
          seed, truth or classifier array (those are used only when named here). A named array
          that does not fit is refused with the arrays that would work, never replaced by another.
          Empty means the active point scalars.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Method"
                         label="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tzeng11" />
          <Entry value="1" text="Kniss3" />
        </EnumerationDomain>
        <Documentation>
          Tzeng11: intensity, gradient magnitude, six face neighbours and position (11 features).
          Kniss3: intensity, gradient magnitude and second derivative along the gradient (3).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

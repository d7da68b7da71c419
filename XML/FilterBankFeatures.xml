<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="FilterBankFeatures"
                 class="vtkFilterBankFeatures"
                 label="Filter Bank Features">
      <Documentation
        short_help="The standard multi-scale filter bank of pixel classification (ilastik's feature families) for the Forest Classifier."
        long_help="Gaussian smoothing, Laplacian of Gaussian, gradient magnitude, difference of Gaussians, structure-tensor and Hessian eigenvalues at several scales, as float point arrays marked as SparseVR features.">
        Filters one scalar point array at every scale sigma of Scales (Gaussian standard
        deviations, default 0.7 1 1.6 3.5 5) with the feature families pixel classification
        tools such as ilastik offer, and adds each as a float point array marked as a SparseVR
        feature, so the Forest Classifier trains on them by default: FB_Gaussian_s (Gaussian
        smoothing G), FB_LaplacianOfGaussian_s (Gxx + Gyy + Gzz), FB_GradientMagnitude_s
        (sqrt(Gx^2 + Gy^2 + Gz^2)), FB_DifferenceOfGaussians_s (G(s) - G(0.66 s)),
        FB_StructureTensorEigenvalues_s_0, _1, _2 (eigenvalues of the outer products of the
        gradient at s, smoothed at 2 s) and FB_HessianEigenvalues_s_0, _1, _2 (eigenvalues of the
        second derivatives at s); eigenvalue 0 is the smallest. s is written with at most three
        decimals (FB_Gaussian_0.7, FB_HessianEigenvalues_1.6_2): 10 arrays per scale, 50 with the
        defaults. The definitions are those of scipy.ndimage (sampled Gaussian kernels truncated
        at 4 sigma, borders mirrored with the border voxel repeated), the reference the team
        compares with; ilastik (VIGRA) differs in its DoG and structure-tensor scales, kernel
        normalisation, border mirroring and eigenvalue order (see the README). A volume one voxel
        thick along an axis is filtered in 2D (derivatives along that axis are 0); so is, at one
        scale, an axis shorter than that scale's Gaussian (4 sigma): its features are those of
        each slice across that axis, as ilastik computes volumes too thin for a scale (a 512 x 512
        x 2 volume gets 2D features at every scale), and a warning names the scales; a scale
        longer than every axis is refused, naming the scales that fit. Values far from 1 (largest
        magnitude above 2^40 or below 2^-40) are filtered as a copy scaled by a power of two,
        which is exact; a feature beyond float's range (the structure tensor of values near
        1e30 reaches 1e60) is refused, naming it and a factor that fits. The output is the input
        with all its arrays plus the features, and field data FilterBankSeconds. The filter works
        on pieces and on requested extents (an Extract Subset of one slice, an MPI rank's piece):
        it reads the ghost layers its kernels need (4 sigma, plus 8 sigma with the structure
        tensor, for the largest scale) and computes only the requested extent, bit for bit the
        whole volume's values there; field data FilterBankComputedVoxels and FilterBankReadVoxels
        count the voxels it computed and read. It refuses, before allocating, a computation that
        would not fit in memory (the requested extent's, not the whole volume's), and NaN or
        infinite voxels.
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
        <Documentation>Image data with a one-component point array to filter (e.g. a Synthetic Scene's Intensity).</Documentation>
      </InputProperty>
      <StringVectorProperty name="Scalars"
                            label="Scalars"
                            command="SetScalarsName"
                            number_of_elements="1"
                            default_values="">
        <SparseVRArrayListDomain name="array_list" role="data" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The one-component point array to filter. By default the input's active point scalars,
          or else its first one-component point array that is not a label, seed, truth or
          classifier array (Label, TrueLabel, Seeds, Probability_..., Uncertainty): those are
          filtered only when named here. A named array that does not fit (several components,
          cell data, missing) is refused with the arrays that would work, never replaced by
          another. NaN and infinite values are refused.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Scales"
                            label="Scales"
                            command="AddScale"
                            clean_command="RemoveAllScales"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="5"
                            default_values="0.7 1 1.6 3.5 5">
        <Documentation>
          Gaussian standard deviations sigma, in voxels (see Scale Units); every scale adds one
          array per family (10 with all families). At least 0.7 (0.3 with only Gaussian Smoothing
          and Difference Of Gaussians): below it the sampled derivative kernels are inaccurate.
          The Gaussian reaches 4 sigma voxels: across an axis shorter than that (n voxels with
          sigma at least (n + 0.5) / 4) the scale's features are computed per slice (2D), with a
          warning; a scale longer than every axis is refused. Each scale once (scales equal to
          three decimals would give the same array names).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GaussianSmoothing"
                         label="Gaussian Smoothing"
                         command="SetGaussianSmoothing"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>FB_Gaussian_s: the array smoothed by a Gaussian of standard deviation s.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LaplacianOfGaussian"
                         label="Laplacian Of Gaussian"
                         command="SetLaplacianOfGaussian"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>FB_LaplacianOfGaussian_s: the sum of the three second derivatives of the Gaussian-smoothed array (blobs and ridges).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GradientMagnitude"
                         label="Gradient Magnitude"
                         command="SetGradientMagnitude"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>FB_GradientMagnitude_s: the length of the Gaussian derivative gradient at s (edges).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DifferenceOfGaussians"
                         label="Difference Of Gaussians"
                         command="SetDifferenceOfGaussians"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          FB_DifferenceOfGaussians_s: G(s) - G(0.66 s), a band-pass of the array (the ratio 0.66
          is ilastik's; its pre-smoothing makes ilastik's inner scale sqrt(s^2 - 0.56) above s = 1).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StructureTensorEigenvalues"
                         label="Structure Tensor Eigenvalues"
                         command="SetStructureTensorEigenvalues"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          FB_StructureTensorEigenvalues_s_0, _1, _2 (ascending): eigenvalues of the outer
          products of the gradient at s, each smoothed by a Gaussian of 2 s (local orientation
          and texture). The most expensive family: its outer smoothing reads 8 s voxels around
          each voxel.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HessianEigenvalues"
                         label="Hessian Eigenvalues"
                         command="SetHessianEigenvalues"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          FB_HessianEigenvalues_s_0, _1, _2 (ascending): eigenvalues of the matrix of second
          Gaussian derivatives at s (tubes, sheets and blobs by their signs).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleUnits"
                         label="Scale Units"
                         command="SetScaleUnits"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Voxels" />
          <Entry value="1" text="Smallest Spacing" />
        </EnumerationDomain>
        <Documentation>
          Voxels (default, as ilastik and scipy.ndimage): sigma in voxels on every axis, whatever
          the spacing. Smallest Spacing: sigma in units of the smallest voxel spacing, so a
          coarser axis is smoothed over proportionally fewer voxels, not at all where that would
          be under 0.7 voxels (the features there are 2D), and derivatives are per smallest spacing.
          For stacks much coarser along one axis (serial-section EM) this gives per-slice features.
          Needs a positive spacing on every axis: a spacing of 0 or below is refused, naming it.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

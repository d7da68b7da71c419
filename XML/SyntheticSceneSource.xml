<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SyntheticScene"
                 class="vtkSyntheticSceneSource"
                 label="Synthetic Scene">
      <Documentation
        short_help="Test volumes with ground truth, modelled on the paper's experiments."
        long_help="Deterministic volumes with a ground-truth label per voxel, for trying and testing classification.">
        Produces image data with the point arrays Intensity (float, active scalars: background 0,
        structures 1, plus Gaussian noise) and TrueLabel (int, classes 1..L, 1 = background), and
        a field-data string array LabelNames naming the classes. Scenes: NoisySpiral (a conical
        spiral tube in noise, the paper's Fig. 10), Alphabet (block letters a, c, g, h of equal
        intensity), OverlappingAlphabet (letters a and g crossing each other), Tubes (a thick
        trunk with thin branches of the same intensity, like the MRI-Aneurysm case) and
        BallsAndRods (balls and thin rods of equal intensity that differ only in shape), Textures
        (regions of equal mean and variance that differ only in texture), Shells (nested spherical
        shells of equal intensity, alternately thin and thick) and Helix (a thin helix wound round
        a thick tube of the same intensity). The same settings always produce the same volume.
      </Documentation>
      <IntVectorProperty name="Scene"
                         label="Scene"
                         command="SetScene"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="NoisySpiral" />
          <Entry value="1" text="Alphabet" />
          <Entry value="2" text="OverlappingAlphabet" />
          <Entry value="3" text="Tubes" />
          <Entry value="4" text="BallsAndRods" />
          <Entry value="5" text="Textures" />
          <Entry value="6" text="Shells" />
          <Entry value="7" text="Helix" />
        </EnumerationDomain>
        <Documentation>
          Which scene to generate. NoisySpiral: 2 classes (background, spiral). Alphabet: 5
          (background, a, c, g, h). OverlappingAlphabet: 3 (background, a, g; where the letters
          cross, the voxels belong to a). Tubes: 3 (background, trunk, branches). BallsAndRods: 3
          (background, balls, rods). Textures: 4 (background, fine, coarse, stripes; every region
          has mean 0.5 and standard deviation 0.25: plane waves of 12 voxels along one diagonal,
          eight random waves of 3 voxels, eight of 9 voxels, one of 6 voxels along x, at 64^3).
          Shells: 3 (background, thin, thick). Helix: 3 (background, helix, tube).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions"
                         label="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="64 64 64">
        <IntRangeDomain name="range" min="1 1 1" max="4096 4096 4096" />
        <Documentation>
          Number of voxels along x, y and z. Shapes scale with the longest axis, so a scene looks
          the same at any resolution; one slice (e.g. 64 64 1) gives the scene's middle slice.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NoiseLevel"
                            label="Noise Level"
                            command="SetNoiseLevel"
                            number_of_elements="1"
                            default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="2" />
        <Documentation>
          Standard deviation of the additive Gaussian noise, relative to the contrast between
          structures (1) and background (0).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of the noise, of the random placement of shapes (BallsAndRods) and of the texture
          waves' directions and phases (Textures).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Spacing"
                            label="Spacing"
                            command="SetSpacing"
                            number_of_elements="3"
                            default_values="1 1 1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1e-9 1e-9 1e-9" />
        <Documentation>Voxel spacing of the output image.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="SparseVR" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HierarchicalCSCFeatures"
                 class="vtkHierarchicalCSCFeatures"
                 label="Hierarchical CSC Features">
      <Documentation
        short_help="Per-voxel features from hierarchical 3D convolutional sparse coding."
        long_help="Learns convolutional dictionaries from the volume, level by level, and outputs the response maps of every atom as per-voxel features for the Forest Classifier.">
        Level 1 learns AtomsPerLevel atoms of FilterSizes[1] voxels per axis from the volume
        and codes the volume with them (convolutional sparse coding by ADMM, paper Sec. 4.2);
        level m+1 learns and codes level m's reconstruction with larger atoms (Sec. 4.3). The
        output is the input (all its arrays passed through, so it chains after Filter Bank
        Features) plus, per level and atom, the response map (the atom convolved with its sparse
        map, CSC_L1_00 ...) and its pooled magnitude (CSC_L1_00_Pooled ...), as Responses says,
        and with Append Position the voxel index normalised to [0, 1] as Position_X, Position_Y,
        Position_Z: 75 features with the defaults, all marked for the Forest Classifier. The
        second output is the dictionary, one image per level (Level1, ...) with point arrays
        Atom_0 ..., for volume rendering the atoms or for coding another volume through the
        Dictionary input. Field data records per level the objective and residual histories
        (CSC_L1_LearningObjective, CSC_L1_CodingPrimalResidual, ...), iterations, seconds and
        lambda_max. A one-slice image is coded in 2D. Large volumes learn on sampled
        sub-volumes and are then coded whole; the filter refuses, before allocating, settings
        that do not fit in memory and says which would. With Auto and a Seeds input it also
        decides whether CSC is worth computing on top of the input's features.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>The volume (image data with a one-component point array to code).</Documentation>
      </InputProperty>
      <InputProperty name="Dictionary" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkMultiBlockDataSet" />
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional: a dictionary to code with instead of learning one, as the Dictionary output
          of this filter gives it (one image block per level with point arrays Atom_0 ...), or
          one image for a single level. Its levels, atom counts and atom sizes must match Levels,
          Atoms Per Level and Filter Sizes on this volume.
        </Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="seed_arrays" attribute_type="point" number_of_components="1" />
        <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional, for Auto: the seeds the Forest Classifier will train on (Seed Editor, Seeds
          From Labels, ...), on the Input's grid (seeds on another extent, origin, spacing or
          direction are refused), with strokes on at least two slices. Auto then
          also decides whether CSC features are worth computing on top of the Input's features.
          Without Auto the seeds are not read.
        </Documentation>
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
          The point array to code (one component; NaN and infinity are refused). By default the
          input's active point scalars, or else its first one-component point array that is not a
          label, seed, truth or classifier array (Label, TrueLabel, Seeds, Probability_..., Uncertainty):
          those are coded only when named here. A named array that does not fit (several
          components, cell data, missing) is refused with the arrays that would work, never
          replaced by another. Empty means the active point scalars.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Auto"
                         label="Auto"
                         command="SetAuto"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Off" />
          <Entry value="1" text="Model size" />
          <Entry value="2" text="Cheapest models" />
        </EnumerationDomain>
        <Documentation>
          Off: code with the properties. Model size: choose Levels, Atoms Per Level and Filter
          Sizes for this volume instead: the largest
          atoms span four times the lag at which the intensity autocorrelation falls below 10%
          (at most 31 voxels and half the shortest axis), each level below halves them down to 5
          voxels (at most 3 levels), and the atoms per level are those of a 16-atom probe
          dictionary, learned on the volume's most varied 32^3 block, that carry at least half
          an equal share of its code energy. With a Seeds input, Auto first decides whether CSC
          adds to the features the input already carries (e.g. Filter Bank Features): a forest
          trained on the seeds of all stroke slices but one labels the seeds of the slice left
          out (mean F1 over the slices); when the input's features alone score within 0.01 of a
          perfect 1, CSC cannot be worth its time and the output is the input without CSC
          arrays; otherwise CSC is computed, and kept. Cheapest models (needs the Seeds input):
          the same validation chooses among the input's features alone (score within 0.01 of
          1, and the validation forests give the left-out seeds their own class with a mean
          probability of at least 0.96), them with CSC at Level Resolution Pyramid (a score
          from 0.7 up: the input's features already tell most seeds apart) and them with CSC at
          Full (below it), coding with Levels, Atoms Per Level and Filter Sizes as set. The score
          (AutoFeatureScores: the input's features' validation score; -1 = not measured), that
          mean probability (AutoFeatureConfidence; -1 = not measured), the families kept
          (AutoFeatures), the resolution chosen (AutoLevelResolution) and the reasons
          (AutoModel) are in the output's field data.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SeedArray"
                            label="Seed Array"
                            command="SetSeedArray"
                            number_of_elements="1"
                            default_values="Seeds"
                            panel_visibility="advanced">
        <SparseVRArrayListDomain name="array_list" role="labels" input_domain_name="seed_arrays">
          <RequiredProperties>
            <Property name="Seeds" function="Input" />
          </RequiredProperties>
        </SparseVRArrayListDomain>
        <Documentation>
          The point array of the Seeds input holding the seed labels (0 = not labeled, 1..L),
          read by Auto only.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Levels"
                         label="Levels"
                         command="SetLevels"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>
          Levels of the hierarchy; level m+1 codes level m's reconstruction. Give one filter size
          per level.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Auto" value="1" inverse="1" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="AtomsPerLevel"
                         label="Atoms Per Level"
                         command="SetAtomsPerLevel"
                         number_of_elements="1"
                         default_values="12">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>
          Atoms (filters) learned at every level; each gives one feature array per response form
          (Responses). Memory and time grow linearly with it. Default 12 (the paper used 24:
          with the filter bank in front, 24 gave the same Dice in twice the time). At most the voxels of the smallest level's atom (its filter size
          clamped to the volume, 125 for 5^3): more would stay zero everywhere. Atoms the coding
          leaves unused (all-zero feature arrays) are counted in a warning.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Auto" value="1" inverse="1" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="FilterSizes"
                         label="Filter Sizes"
                         command="SetFilterSize"
                         clean_command="RemoveAllFilterSizes"
                         repeat_command="1"
                         use_index="1"
                         number_of_elements_per_command="1"
                         number_of_elements="3"
                         default_values="7 15 31">
        <IntRangeDomain name="range" min="1" max="255" />
        <Documentation>
          Atom size in voxels per axis, one per level (the paper's 7 15 31). Sizes larger than an
          axis are cut to it, so a one-slice image gets flat 2D atoms.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Auto" value="1" inverse="1" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="LevelResolution"
                         label="Level Resolution"
                         command="SetLevelResolution"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Full" />
          <Entry value="1" text="Pyramid" />
        </EnumerationDomain>
        <Documentation>
          The grid each level is coded on. Full: the volume's, at every level (the paper's).
          Pyramid: level m is coded on its input reduced by 2^(m-1) per axis (binomial
          prefilter, then every other voxel), with atoms of Filter Sizes / 2^(m-1) voxels, and
          its responses are interpolated back to the volume's grid: the large atoms' levels
          cost 1/8 and 1/64 of their voxels. In blocks (Block Voxels, a Feature Folder, a
          volume that does not fit, Distributed Coding Blocks) each level's blocks and halos
          live on its reduced grid, so its halos shrink with it; Distributed Coding Slabs
          splits each level's reduced grid over the ranks.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InitialAtoms"
                         label="Initial Atoms"
                         command="SetInitialAtoms"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Random" />
          <Entry value="1" text="Patches" />
        </EnumerationDomain>
        <Documentation>
          Where dictionary learning starts. Random: atoms of independent normal values (the
          paper's). Patches (default): patches of the level's input around the peaks of its
          local energy, so that the atoms start from the volume's structures and the features
          depend less on Random Seed.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Responses"
                         label="Responses"
                         command="SetResponses"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Raw" />
          <Entry value="1" text="Pooled" />
          <Entry value="2" text="Raw and Pooled" />
        </EnumerationDomain>
        <Documentation>
          The feature arrays of every atom. Raw: its response map, the atom convolved with its
          sparse map (CSC_L1_00, ...; the paper's features). Pooled: the response's magnitude
          smoothed by a Gaussian of a quarter of the atom's size (CSC_L1_00_Pooled, ...), the local
          energy of the atom's use, which tells textures apart where the raw map flickers from
          voxel to voxel. Raw and Pooled (default): both.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Lambda"
                            label="Lambda"
                            command="SetLambda"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Weight of the sparsity (l1) term, in units of the standardised signal when Normalize is
          on: larger values give sparser codes and smoother responses. It must stay below each
          level's lambda_max (recorded in the field data), else the codes are all zero.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Rho"
                            label="Rho"
                            command="SetRho"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          ADMM penalty of sparse coding: 0 starts at 5 x Lambda^0.7 (Lambda relative to the
          signal's standard deviation) and adapts it by residual balancing; a positive value
          fixes it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Relaxation"
                            label="Relaxation"
                            command="SetRelaxation"
                            number_of_elements="1"
                            default_values="1.8"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1.99" />
        <Documentation>ADMM over-relaxation factor in (0, 2); 1 means none.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LearningIterations"
                         label="Learning Iterations"
                         command="SetLearningIterations"
                         number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Outer dictionary learning iterations per level (one sparse coding and one dictionary
          update step each); 0 keeps the random initial atoms.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CodingIterations"
                         label="Coding Iterations"
                         command="SetCodingIterations"
                         number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="1" max="10000" />
        <Documentation>
          Maximum iterations of coding the whole volume with the learned atoms, per level; coding
          stops earlier when the Tolerance is met.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance"
                            label="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Coding stops when both normalised ADMM residuals (primal and dual) are below this.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BlackoutFraction"
                            label="Blackout Fraction"
                            command="SetBlackoutFraction"
                            number_of_elements="1"
                            default_values="0.125">
        <DoubleRangeDomain name="range" min="0" max="0.95" />
        <Documentation>
          Share of the sparse maps left out of every dictionary update (paper Sec. 4.2.2): half of
          them the most used, half at random, so that a few atoms do not do all the work. 0 turns
          blackout off.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Boundary"
                         label="Boundary"
                         command="SetBoundary"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Circular" />
          <Entry value="1" text="Padded" />
        </EnumerationDomain>
        <Documentation>
          Circular treats the volume as periodic (fastest, least memory; atoms near a face also
          see the opposite face). A length with a prime factor above 7 (e.g. 103 or 131) slows
          every Fourier transform, so such an axis is coded over the volume continued past its
          high face by its mirror image to the next length without one, even along x (103 x 94 x
          161 is coded as 108 x 96 x 162), and cropped back. Padded extends every axis by the atom size with
          the volume's mirror image and crops back (more memory and time, most at the last level).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Normalize"
                         label="Normalize"
                         command="SetNormalize"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Standardise every level's input to zero mean and unit variance before coding, so that
          Lambda means the same at every level and for any intensity range. Off, the values are
          coded as they are, in single precision: a volume whose voxel count times largest
          magnitude exceeds 1e36 is refused, naming the range and a factor that fits.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Hierarchical"
                         label="Hierarchical"
                         command="SetHierarchical"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Level m+1 learns and codes the approximation that level m reconstructs (the paper's
          hierarchy). Off: every level learns and codes the volume itself with its own atom size,
          which gives multi-scale features without the hierarchy (the paper's ablation).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AppendPosition"
                         label="Append Position"
                         command="SetAppendPosition"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the voxel index normalised to [0, 1] as the features Position_X,
          Position_Y and Position_Z (the paper's 75-dimensional feature vector).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed"
                         label="Random Seed"
                         command="SetRandomSeed"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Seed of the random initial atoms, the sampling of sub-volumes and blackout: the same seed
          gives the same features whatever the number of threads.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LearningVoxels"
                            label="Learning Voxels"
                            command="SetLearningVoxels"
                            number_of_elements="1"
                            default_values="262144"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="4096" />
        <Documentation>
          Dictionaries are learned on the whole volume when it has at most this many voxels (per
          level, counting padding), otherwise on a mosaic of sampled sub-volumes of about this
          size; the whole volume is always coded.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="BlockVoxels"
                            label="Block Voxels"
                            command="SetBlockVoxels"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <Documentation>
          Largest block, in voxels, the volume is coded in. 0 (default) = automatic: the whole
          volume at once when it fits in memory, else blocks as large as the memory allows (with
          a warning); on N MPI ranks see Distributed Coding.
          A positive value codes in blocks of at most this many voxels even when the whole would
          fit. Blocks are coded with halos and cropped, with one dictionary and the whole
          volume's statistics, so their features differ from whole-volume coding only near the
          blocks' faces.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="DistributedCoding"
                         label="Distributed Coding"
                         command="SetDistributedCoding"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Slabs" />
          <Entry value="1" text="Blocks" />
        </EnumerationDomain>
        <Documentation>
          How several MPI ranks code the volume (one process ignores it). Slabs (default): every
          level is coded whole, its coding grid split in z-slabs over the ranks, so the features
          are those one process computes and each rank holds its share of the coder's memory;
          the Fourier transforms exchange data between all ranks at every iteration. Blocks:
          each rank codes its piece with a halo of Block Halo atom widths and crops it back
          (less communication, features that differ near the pieces' faces). A positive Block
          Voxels also codes in blocks.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BlockHalo"
                            label="Block Halo"
                            command="SetBlockHalo"
                            number_of_elements="1"
                            default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="16" />
        <Documentation>
          Halo a block (or an MPI rank's piece) is coded with on every side, in atom widths of
          each level; it is cropped back after coding. Larger halos bring the blocks' features
          closer to whole-volume coding at the cost of coding more voxels.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FeatureFolder"
                            label="Feature Folder"
                            command="SetFeatureFolder"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <FileListDomain name="files" />
        <Hints>
          <UseDirectoryName />
        </Hints>
        <Documentation>
          Folder where the feature arrays are kept in files instead of memory; empty (default) =
          in memory. For volumes whose features do not fit in memory (the 72 default arrays of a
          512^3 volume are 36 GiB): the volume is then coded in blocks and each block's features
          are written to the files, so memory holds one block's coding. The folder needs the
          features' size in free space; the files are deleted with the arrays. Filters reading
          the features (the Forest Classifier) then read them at disk speed.
        </Documentation>
      </StringVectorProperty>
      <!-- the properties panel shows a repeatable list without its label: the group names it -->
      <PropertyGroup label="Filter Sizes (voxels per axis, one per level)">
        <Property name="FilterSizes" />
      </PropertyGroup>
      <OutputPort name="Features" index="0" />
      <OutputPort name="Dictionary" index="1" />
      <Hints>
        <ShowInMenu category="SparseVR" />
        <!-- Apply shows the features; the dictionary (atoms to volume-render, or to code another
             volume with) only when asked for -->
        <View type="None" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="gumImageSource" class="gumImageSource" label="gum Image Source">
      <Documentation short_help="Synthetic volumes after the thesis's uniform-grid examples."
                     long_help="Generates noisy blobs, a branching vessel tree (CTA-like) or a three-material block (engine-like), reproducible from a seed.">
        Generates a synthetic volume with the character of the examples of M. Kraus, "Direct
        Volume Visualization of Geometrically Unpleasant Meshes" (2003), §5.2.2: a dozen noisy
        Gaussian blobs; a branching tree of tubes down to about one voxel thick on a dark noisy
        background with small bright specks (like a CT angiogram); or a block of one alloy with
        bores of a second alloy and air channels, with noise (like the engine block). Point
        scalars "Intensity" in [0, 255]; spacing 1, origin 0. The same type, dimensions and seed
        always give the same volume.
      </Documentation>
      <IntVectorProperty name="ImageType" command="SetImageType" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Noisy Blobs"/>
          <Entry value="1" text="Vessel Tree (CTA-like)"/>
          <Entry value="2" text="Three Materials (engine-like)"/>
        </EnumerationDomain>
        <Documentation>Which volume to generate.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3"
                         default_values="64 64 64">
        <IntRangeDomain name="range" min="1 1 1" max="1024 1024 1024"/>
        <Documentation>Number of points along x, y and z (1 to 1024 each; a 1 makes a 2D
        image). The scene is defined in the unit cube and sampled at this resolution.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the layout (blob positions, tree branching) and of the noise.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputScalarType" command="SetOutputScalarType"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="unsigned char"/>
          <Entry value="1" text="unsigned short (x 257)"/>
          <Entry value="2" text="float"/>
        </EnumerationDomain>
        <Documentation>Scalar type of the output: 8-bit (rounded), 16-bit (scaled by 257) or
        float.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="gumTopologyGuidedDownsampling" class="gumTopologyGuidedDownsampling"
                 label="gum Topology-Guided Downsampling">
      <Documentation short_help="Downsample an image keeping the exact values of its critical points."
                     long_help="Mip-map levels of an image built by selecting critical values per 2x2x2 group (Kraus 2003, §5.2.2), or by averaging or subsampling.">
        Halves the resolution of an image per level. With the method Topology (Kraus 2003,
        §5.2.2), every point of the current level is classified as regular, minimum, maximum or
        saddle (a virtual five-tetrahedra decomposition, the triangulated cuboctahedron as link,
        mirrored boundary), and each disjoint 2x2x2 group (2x2 in 2D) is replaced by the value of
        its most important critical point (its only one; the extremum among saddles; the
        extremum or saddle farthest from the group's average), or the average when it has none.
        Maxima are not lowered and minima not raised, so the isosurfaces of coarse levels keep
        far more of their components than with averaging. Average and Subsample are the
        classic mip-map rules, for comparison. An axis of n points becomes ceil(n/2) points
        (odd axes: the last group holds one layer); an axis of one point is kept. The selected
        array keeps its type and name; the other numeric point arrays are carried: each coarse
        point takes the values of the point whose value was selected, or the group's average
        where its value is the average.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" label="Scalars">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to downsample (cell data must first be converted with
        Cell Data to Point Data).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Component" command="SetComponent" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Component of a multi-component array (the output has that component
        only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Topology-guided"/>
          <Entry value="1" text="Average (2x2x2)"/>
          <Entry value="2" text="Subsample"/>
        </EnumerationDomain>
        <Documentation>Topology-guided: the six selection rules of Kraus 2003, §5.2.2. Average:
        the mean of each group (integer types rounded). Subsample: the first point of each
        group.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfLevels" command="SetNumberOfLevels" number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="30"/>
        <Documentation>How many times the resolution is halved (each level is computed from the
        previous one, its critical points classified anew). Ignored when Target Size is set.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TargetSize" command="SetTargetSize" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>When above 0: halve until no axis has more points than this (e.g. 64
        for a 64-cubed preview of a 512-cubed volume: 3 levels).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepGlobalExtrema" command="SetKeepGlobalExtrema"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Topology-guided only: the groups holding the global maximum and minimum
        select them, so every level keeps the data range exactly (gum's addition; the thesis's
        rule 6 can drop one when its group holds an extremum farther from the average).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Neighbourhood" command="SetNeighbourhood" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cuboctahedron everywhere (thesis)"/>
          <Entry value="1" text="Exact decomposition (18 or 6 neighbours)"/>
        </EnumerationDomain>
        <Documentation>The link that classifies a point: the triangulated cuboctahedron (18
        neighbours; 8 in 2D) for every point, as in the thesis's examples, or the link of the
        actual five-tetrahedra decomposition, which alternates between the cuboctahedron and the
        octahedron (6 neighbours; 8 and 4 in 2D) with the parity of the point.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeneratePyramid" command="SetGeneratePyramid" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also output every level (level 0 = the input) as a multiblock data set on
        the second output port, for level-of-detail use.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Worker threads; 0 uses every hardware thread.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Coarsest Level" index="0"/>
      <OutputPort name="Pyramid" index="1"/>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="gumCriticalPoints" class="gumCriticalPoints" label="gum Critical Points">
      <Documentation short_help="Classify image points as regular, minimum, maximum or saddle."
                     long_help="Critical-point classification of image data through a virtual simplicial decomposition and lookup tables (Kraus 2003, §5.2.1).">
        Adds a point array CriticalType (0 regular, 1 minimum, 2 maximum, 3 saddle) and the
        counts gumNumberOfRegularPoints, gumNumberOfMinima, gumNumberOfMaxima and
        gumNumberOfSaddles in field data. Each point's neighbours on its link (Kraus 2003,
        §5.2.1: the triangulated cuboctahedron of a five-tetrahedra decomposition, 8 neighbours
        in 2D) are marked higher or not; the number of connected groups of equal marks decides
        (one: extremum, two: regular, more: saddle), through a lookup table built once from
        every marking. Equal values are ordered by point index; missing neighbours at the
        boundary are mirrored; NaN points are regular.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" label="Scalars">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to classify.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Component" command="SetComponent" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Component of a multi-component array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Neighbourhood" command="SetNeighbourhood" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cuboctahedron everywhere (thesis)"/>
          <Entry value="1" text="Exact decomposition (18 or 6 neighbours)"/>
        </EnumerationDomain>
        <Documentation>The link that classifies a point (see gum Topology-Guided Downsampling).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="gumAdaptiveVolumeTexture" class="gumAdaptiveVolumeTexture"
                 label="gum Adaptive Volume Texture">
      <Documentation short_help="What an adaptive volume texture of an image reconstructs, and what it costs."
                     long_help="Blocks at the coarsest level within an error bound, empty blocks shared, packed into one 3D texture with an index texture (Kraus 2003, §5.3).">
        Splits the image into blocks (neighbours share their face layer), stores every block at
        the coarsest level of a 2x2x2 hierarchy whose trilinear reconstruction stays within the
        error bound of the full-resolution data, lets all empty blocks share one packed block,
        makes shared faces consistent so the reconstruction is continuous across blocks, and packs
        everything into one 3D texture addressed through an index texture (Kraus 2003, §5.3,
        Eqs. 5.1-5.3). The output is the reconstruction (float, full resolution) with the point
        array AdaptiveLevel (the level of each point's block; -1 = empty), and in field data the
        memory of packed + index texture against the full texture, their ratio and the error
        reached.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" label="Scalars">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array (cell data must first be converted with Cell Data to
        Point Data).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Component" command="SetComponent" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Component of a multi-component array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlockSize" command="SetBlockSize" number_of_elements="1"
                         default_values="17">
        <EnumerationDomain name="enum">
          <Entry value="3" text="3"/>
          <Entry value="5" text="5"/>
          <Entry value="9" text="9"/>
          <Entry value="17" text="17"/>
          <Entry value="33" text="33"/>
          <Entry value="65" text="65"/>
          <Entry value="129" text="129"/>
        </EnumerationDomain>
        <Documentation>Points per block edge, the shared face layer included (2^k + 1). Larger
        blocks: less index data and replication; smaller: more adaptive.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ErrorBound" command="SetErrorBound" number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The largest reconstruction error allowed per block, a fraction of the
        array's range when Error Bound Is Relative is on (0.01 = 1 %), else in scalar units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ErrorBoundIsRelative" command="SetErrorBoundIsRelative"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>The error bound is a fraction of the array's range.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Norm" command="SetNorm" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="L-infinity (every point)"/>
          <Entry value="1" text="L2 (RMS per block)"/>
        </EnumerationDomain>
        <Documentation>How a block's error is measured against the full-resolution data.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LevelSource" command="SetLevelSource" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Average (2x2x2)"/>
          <Entry value="1" text="Subsample"/>
          <Entry value="2" text="Topology-guided"/>
        </EnumerationDomain>
        <Documentation>Where the coarser levels come from: filtered averages, every second point,
        or the topology-guided downsampling of Kraus 2003, §5.2.2.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseEmptyRange" command="SetUseEmptyRange" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Blocks whose values all lie in Empty Range are empty and share one packed
        block holding the range's lower end.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EmptyRange" command="SetEmptyRange" number_of_elements="2"
                            default_values="0 0">
        <Documentation>The closed range of empty values (e.g. 0 0 for a background of zeros).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>Worker threads; 0 uses every hardware thread.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="gumMeshSource" class="gumMeshSource" label="gum Mesh Source">
      <Documentation short_help="Synthetic unpleasant tetrahedral meshes from Kraus 2003."
                     long_help="Generates the thesis's synthetic tetrahedral meshes, sized by a cell count and reproducible from a seed.">
        Generates one of the synthetic tetrahedral meshes used in M. Kraus, "Direct Volume
        Visualization of Geometrically Unpleasant Meshes" (2003): the sphere-distance cube of
        Fig. 3.3 (convex), a tube around a trefoil knot (Fig. 4.2, non-convex), a heat-sink-like
        block with fins and a closed cubic cavity (non-convex), or Williams' three-tetrahedron
        visibility cycle (Fig. 4.21). All cells are positively oriented and face-conforming;
        one point scalar is attached.
      </Documentation>
      <IntVectorProperty name="MeshType" command="SetMeshType" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sphere Distance (convex)"/>
          <Entry value="1" text="Trefoil Tube (non-convex)"/>
          <Entry value="2" text="Heat Sink (non-convex, cavity)"/>
          <Entry value="3" text="Three-Tetrahedron Cycle"/>
        </EnumerationDomain>
        <Documentation>Which mesh to generate.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="TargetNumberOfCells" command="SetTargetNumberOfCells"
                            number_of_elements="1" default_values="20000">
        <IntRangeDomain name="range" min="1" max="20000000"/>
        <Documentation>Approximate number of tetrahedra (1 to 20,000,000; from 1,000 on the result
        is within a factor of about 1.5, below that each mesh has a minimum size of a few hundred
        cells). Ignored by the three-tetrahedron cycle.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the interior-point jitter; the same seed gives the same mesh.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Jitter" command="SetJitter" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.25"/>
        <Documentation>Random displacement of interior points as a fraction of the local
        spacing (0 = regular). Never inverts a cell.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

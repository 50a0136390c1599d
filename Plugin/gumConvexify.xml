<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="gumConvexify" class="gumConvexify" label="gum Convexify">
      <Documentation short_help="Fill the gaps between a tetrahedral mesh and its convex hull with imaginary cells."
                     long_help="Tetrahedralizes the space between a non-convex tetrahedral mesh and its convex hull, and every internal void, with imaginary tetrahedra (Kraus 2003, section 4.1).">
        Convexification after Williams (M. Kraus 2003, section 4.1): the region between the
        mesh boundary and its convex hull, and every internal void, is tetrahedralized without
        splitting any boundary triangle of the mesh (TetGen's constrained tetrahedralization of
        the hull, with the exact hull from CGAL as the check). The result is a convex,
        face-conforming mesh: the input points and cells first, unchanged, then the imaginary
        cells. The cell array Imaginary is 1 on imaginary and 0 on real cells; the input's cell
        arrays are 0 on imaginary cells. Points are added only where TetGen needs a Steiner
        point strictly inside a gap; their point data is interpolated from the original points
        they are connected to (inverse squared distance). Field data: gumNumberOfImaginaryCells,
        gumNumberOfNewPoints, gumNumberOfGapRegions, gumAlreadyConvex. A mesh that is already
        convex passes through with no imaginary cell. On an error (inverted, degenerate or
        non-tetrahedral cells, duplicate points, a self-intersecting boundary, TetGen out of time
        or memory) the message names the boundary surface that failed and the output is
        empty. Run gum Clean Tetrahedra first.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1"
                            default_values="300">
        <DoubleRangeDomain name="range" min="0.01" max="1000000"/>
        <Documentation>Wall-clock limit of one TetGen run, in seconds (default 300). TetGen is
        stopped when it runs longer, and the filter reports an error.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MemoryLimit" command="SetMemoryLimit" number_of_elements="1"
                            default_values="8192">
        <DoubleRangeDomain name="range" min="1" max="10000000"/>
        <Documentation>Memory TetGen may allocate, in MiB (default 8192). TetGen runs in a child
        process whose address space is limited to what the server already maps plus this
        amount.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfSteinerPoints"
                            command="SetMaximumNumberOfSteinerPoints" number_of_elements="1"
                            default_values="-1">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>Largest number of points TetGen may add strictly inside the gaps (never
        on a boundary face of the mesh); -1 (default) means no limit, 0 forbids them.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Validate" command="SetValidate" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Check the result: every cell positively oriented, every interior face
        shared by exactly two cells, one convex boundary equal to the convex hull (about the
        cost of one mesh analysis).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RunInChildProcess" command="SetRunInChildProcess"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Run TetGen in a child process, where the time and memory limits apply
        and a TetGen crash cannot take the server down (default on). Off runs it in the server
        process without limits.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

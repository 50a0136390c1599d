<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="gumEdgeCollapse" class="gumEdgeCollapse" label="gum Edge Collapse">
      <Documentation short_help="Simplify a convexified tetrahedral mesh by edge collapses with local validity tests."
                     long_help="Edge-collapse simplification of a convexified tetrahedral mesh (Kraus 2003, section 4.2): inversion test over all vertex neighbours including imaginary cells, convex-hull preservation, loop guard, topology tests, error bounds.">
        Simplifies the output of gum Convexify by edge collapses (M. Kraus 2003, section 4.2).
        In a convexified mesh every self-intersection an edge collapse could cause inverts an
        imaginary cell, so a collapse is accepted when no vertex neighbour of the edge, imaginary
        cells included, inverts (exact predicate). Hull vertices never move: with Insert Hull
        Cells the real cells may leave a hull vertex, which keeps its hull faces through new
        imaginary cells (thesis §4.2.2, Fig. 4.10); the endless-loop guard stops the collapses those cells would invite.
        The type-based topology tests (§4.2.2) keep the real part's connectivity and face
        connectivity. Edges go cheapest first: quadric distance to the original boundary planes plus
        Scalar Weight times the scalar change. Output: the simplified mesh with its Imaginary
        array and the input's point arrays (moved points: the average of the merged ones); field
        data gumNumberOfCollapses, gumNumberOfRealCells, gumNumberOfInsertedHullCells,
        gumMaximumScalarError; second output: one table row per collapse (Step, RealCells, Cost).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"
                          optional="1"/>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2" label="Scalars">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point scalar whose change enters the cost and the error bound.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TargetReduction" command="SetTargetReduction"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="0.999"/>
        <Documentation>Fraction of the real cells to remove (0 to 0.999, default 0.5). The
        filter stops earlier when no edge passes the tests.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="TargetNumberOfCells" command="SetTargetNumberOfCells"
                            number_of_elements="1" default_values="-1">
        <Documentation>Number of real cells to simplify to; -1 (default) uses Target Reduction
        instead. 0 with an error bound: simplify until the bound stops it.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="MaximumScalarError" command="SetMaximumScalarError"
                            number_of_elements="1" default_values="-1">
        <Documentation>Largest change of the interpolated scalar at any original point, in the
        scalar's unit; negative (default) means no bound. Checked at every collapse.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumBoundaryError" command="SetMaximumBoundaryError"
                            number_of_elements="1" default_values="-1">
        <Documentation>Largest quadric distance of a moved boundary vertex to the original
        boundary planes around it, as a fraction of the bounding-box diagonal; negative (default)
        means no bound.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ScalarWeight" command="SetScalarWeight" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Weight of the scalar change (relative to the scalar range) against the
        geometric error (relative to the diagonal) in the cost. Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="VertexPlacement" command="SetVertexPlacement"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Midpoint"/>
          <Entry value="1" text="Endpoint"/>
          <Entry value="2" text="Best of both"/>
          <Entry value="3" text="Optimal (quadric)"/>
        </EnumerationDomain>
        <Documentation>Where the merged vertex goes: the edge midpoint (the thesis's
        choice), the cheaper valid endpoint (points keep their positions), the cheapest valid
        of the three, or the minimum of the edge's quadric of boundary planes and scalar error
        (falling back to the other three). Hull vertices never move.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EdgeSelection" command="SetEdgeSelection"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Greedy (exact order)"/>
          <Entry value="1" text="Multiple choice (fast)"/>
        </EnumerationDomain>
        <Documentation>How the next edge is chosen. Greedy: always the cheapest edge of the
        whole mesh (a priority queue). Multiple choice (after Wu and Kobbelt 2002): each step
        draws a few random edges and collapses the cheapest valid one below a rising cost
        threshold; faster on large meshes and strong reductions (1 M cells, 90 %: about 2
        times the collapses per second), at some extra error; the same seed always gives the
        same mesh. Every validity test and error bound applies in both.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CandidatesPerStep" command="SetCandidatesPerStep"
                         number_of_elements="1" default_values="8"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="EdgeSelection" value="1"/>
        </Hints>
        <Documentation>Multiple choice: random edges drawn per step (default 8).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetRandomSeed"
                         number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="EdgeSelection" value="1"/>
        </Hints>
        <Documentation>Multiple choice: seed of the random draws (default 1).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="60">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Edges of the real boundary whose dihedral angle exceeds this (degrees) are
        feature edges and are kept: their vertices only slide along them, corners never move.
        180 turns the test off. Default 60.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FoldOverAngle" command="SetFoldOverAngle"
                            number_of_elements="1" default_values="90"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="180"/>
        <Documentation>No real boundary face around a collapsed edge may turn its normal by more
        than this (degrees). 180 turns the test off. Default 90.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumRelativeVolume" command="SetMinimumRelativeVolume"
                            number_of_elements="1" default_values="1e-6"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.0999"/>
        <Documentation>No slivers: a collapse may not leave a changed cell whose volume is below
        this times the cube of its longest edge (a regular tetrahedron has 0.118). The default
        refuses only near-flat cells; 0 turns the test off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="InsertHullCells" command="SetInsertHullCells"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Convex-hull preservation (§4.2.2): let real cells leave a hull vertex, which keeps its hull faces through
        new imaginary cells. Off: edges at the hull may only collapse onto the hull vertex.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LoopGuard" command="SetLoopGuard" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Endless-loop guard (§4.2.2): do not collapse an edge whose neighbours are all imaginary when one of
        its vertices is on the hull with only imaginary neighbours. Without it the simplification
        can cycle (it is then stopped after a bounded number of collapses, with a warning).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoNewConnections" command="SetNoNewConnections"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Topology test "no new connections" (§4.2.2): reject collapses that could connect cells of one type (real or
        imaginary) that were not connected.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoDisconnections" command="SetNoDisconnections"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Topology test "no disconnections" (§4.2.2): reject collapses that could disconnect cells of one type (an isolated
        edge neighbour).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NoNewFaceConnections" command="SetNoNewFaceConnections"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Topology test "no new face connections" (§4.2.2): reject collapses that could face-connect cells of one type (an
        actively isolated edge neighbour). Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="KeepImaginaryCells" command="SetKeepImaginaryCells"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the imaginary cells in the output (a convex mesh for exact sorting);
        off outputs the real cells only.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Collapses" index="1"/>
      <Hints>
        <ShowInMenu category="gum"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

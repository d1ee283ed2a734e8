<!-- SPDX-FileCopyrightText: Copyright (c) DualVisibility developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- The built-in PET-CT phantom: port 0 CT (HU), port 1 PET (SUV). -->
    <SourceProxy name="PETCTPhantom" class="vtkPETCTPhantomSource" label="PET-CT Phantom">
      <Documentation short_help="Synthetic whole-body PET-CT study">
        A synthetic whole-body PET-CT study on one world frame (mm): output 0 is a CT in
        Hounsfield units, output 1 a PET in SUV on its own, coarser grid, with lesions in
        uptake ranges shared with normal organs.
      </Documentation>
      <OutputPort name="CT" index="0" />
      <OutputPort name="PET" index="1" />
      <IntVectorProperty name="CTDimensions" command="SetCTDimensions" number_of_elements="3"
                         default_values="128 80 232">
        <IntRangeDomain name="range" min="1 1 1" />
      </IntVectorProperty>
      <DoubleVectorProperty name="CTSpacing" command="SetCTSpacing" number_of_elements="3"
                            default_values="4 4 4">
        <DoubleRangeDomain name="range" min="0.01 0.01 0.01" />
      </DoubleVectorProperty>
      <IntVectorProperty name="PETDimensions" command="SetPETDimensions" number_of_elements="3"
                         default_values="64 40 116">
        <IntRangeDomain name="range" min="1 1 1" />
      </IntVectorProperty>
      <DoubleVectorProperty name="PETSpacing" command="SetPETSpacing" number_of_elements="3"
                            default_values="8 8 8">
        <DoubleRangeDomain name="range" min="0.01 0.01 0.01" />
      </DoubleVectorProperty>
      <IntVectorProperty name="Noise" command="SetNoise" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

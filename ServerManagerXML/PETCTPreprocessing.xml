<!-- SPDX-FileCopyrightText: Copyright (c) DualVisibility developers -->
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ResamplePETToCTGrid" class="vtkResamplePETToCTGrid"
                 label="Resample PET To CT Grid">
      <Documentation short_help="Resamples a PET onto a CT's grid in world coordinates">
        The PET (Input) sampled trilinearly at the CT's grid points (CTGrid), in world
        coordinates, direction matrices included; 0 (OutsideValue) outside the PET. The PET's
        field data (SUVFactor ...) is kept.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The PET (any image: its first component is resampled).</Documentation>
      </InputProperty>
      <InputProperty name="CTGrid" command="SetInputConnection" port_index="1"
                     label="CT Grid">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The CT whose grid the output takes.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="OutsideValue" command="SetOutsideValue"
                            number_of_elements="1" default_values="0">
        <Documentation>The value of points outside the PET.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="DualVisibility" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="CTBedRemoval" class="vtkCTBedRemoval" label="CT Bed Removal">
      <Documentation short_help="Removes the table, linen and air from a CT">
        Keeps the body: threshold (Otsu's, or fixed), optional subtraction of a bed template
        (a CT of the empty table), optional opening, the largest connected component, holes
        filled slice by slice. Output 0: the cleaned CT (-1000 HU outside the body); output 1:
        the body mask. Field data: BodyThresholdHU and voxel counts.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Documentation>The CT in Hounsfield units.</Documentation>
      </InputProperty>
      <InputProperty name="BedTemplate" command="SetInputConnection" port_index="1"
                     null_on_empty="1" label="Bed Template">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional: a CT of the empty table in the same frame; what is above the threshold in
          it is removed.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="ThresholdMode" command="SetThresholdMode" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Otsu (adaptive)" />
          <Entry value="1" text="Fixed" />
        </EnumerationDomain>
        <Documentation>
          Otsu: Otsu's threshold of the HU histogram (-1024 to 400), kept within -800 to -250
          HU; Fixed: BodyThreshold.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BodyThreshold" command="SetBodyThreshold"
                            number_of_elements="1" default_values="-500">
        <Documentation>The body threshold (HU) when ThresholdMode is Fixed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OpeningRadius" command="SetOpeningRadius"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Half-size (mm) of the opening that detaches thin structures touching the body; 0:
          none.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FillHoles" command="SetFillHoles" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Fill what the body encloses, slice by slice (lungs, bowel gas).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundValue" command="SetBackgroundValue"
                            number_of_elements="1" default_values="-1000">
        <Documentation>The cleaned CT's value outside the body (HU).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Cleaned CT" index="0" />
      <OutputPort name="Body Mask" index="1" />
      <Hints>
        <ShowInMenu category="DualVisibility" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

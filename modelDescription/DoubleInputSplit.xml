<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DoubleInputSplit" guid="{2dbd8fc8-134b-fe44-9794-fb909c437815}" description="Double-input split-torque transmission ([Double-input split n.d.] Table 1): two speed-driven engines, torque-driven rotor" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="DoubleInputSplit" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1e6"/>
      <DisplayUnit name="mm" factor="1e3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="1e-3"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="1e-3"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="1e-3"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1e3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="lifecycle and step events"/>
    <Category name="logAdvice" description="advice about the physics and the numbers (what real gears would not do, an unusual value, a tolerance taken within its range): logged as warnings, the call returns fmi2OK"/>
    <Category name="logStatusDiscard" description="steps refused before they ran (fmi2Discard), with the reason"/>
    <Category name="logStatusError" description="calls that returned fmi2Error, with the reason"/>
    <Category name="logStatusFatal" description="calls that returned fmi2Fatal"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="1e-4" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="right_input.speed" valueReference="0" description="prescribed speed at port right_input" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="1047.1975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.torque" valueReference="1" description="torque the port shaft applies to the train at right_input, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.angle" valueReference="2" description="angle of port node right_input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.power" valueReference="3" description="mean power the port right_input put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.speed" valueReference="4" description="prescribed speed at port left_input" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="1047.1975511965977"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.torque" valueReference="5" description="torque the port shaft applies to the train at left_input, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.angle" valueReference="6" description="angle of port node left_input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.power" valueReference="7" description="mean power the port left_input put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.torque" valueReference="8" description="torque applied at port rotor, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-28224.6"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.speed" valueReference="9" description="speed of port node rotor" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.angle" valueReference="10" description="angle of port node rotor" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.power" valueReference="11" description="mean power the port rotor put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte" valueReference="12" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.force" valueReference="13" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.stiffness" valueReference="14" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ste" valueReference="15" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte_rms" valueReference="16" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.dte_pp" valueReference="17" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.contact" valueReference="18" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.force_max" valueReference="19" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.power_loss" valueReference="20" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.friction_force" valueReference="21" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.friction_coefficient_used" valueReference="22" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte" valueReference="23" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.force" valueReference="24" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.stiffness" valueReference="25" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ste" valueReference="26" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte_rms" valueReference="27" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.dte_pp" valueReference="28" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.contact" valueReference="29" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.force_max" valueReference="30" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.power_loss" valueReference="31" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.friction_force" valueReference="32" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.friction_coefficient_used" valueReference="33" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte" valueReference="34" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.force" valueReference="35" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.stiffness" valueReference="36" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ste" valueReference="37" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte_rms" valueReference="38" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.dte_pp" valueReference="39" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.contact" valueReference="40" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.force_max" valueReference="41" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.power_loss" valueReference="42" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.friction_force" valueReference="43" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.friction_coefficient_used" valueReference="44" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte" valueReference="45" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.force" valueReference="46" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.stiffness" valueReference="47" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ste" valueReference="48" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte_rms" valueReference="49" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.dte_pp" valueReference="50" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.contact" valueReference="51" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.force_max" valueReference="52" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.power_loss" valueReference="53" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.friction_force" valueReference="54" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.friction_coefficient_used" valueReference="55" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte" valueReference="56" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.force" valueReference="57" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.stiffness" valueReference="58" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ste" valueReference="59" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte_rms" valueReference="60" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.dte_pp" valueReference="61" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.contact" valueReference="62" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.force_max" valueReference="63" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.power_loss" valueReference="64" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.friction_force" valueReference="65" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.friction_coefficient_used" valueReference="66" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte" valueReference="67" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.force" valueReference="68" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.stiffness" valueReference="69" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ste" valueReference="70" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte_rms" valueReference="71" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.dte_pp" valueReference="72" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.contact" valueReference="73" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.force_max" valueReference="74" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.power_loss" valueReference="75" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.friction_force" valueReference="76" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.friction_coefficient_used" valueReference="77" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte" valueReference="78" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.force" valueReference="79" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.stiffness" valueReference="80" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ste" valueReference="81" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte_rms" valueReference="82" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.dte_pp" valueReference="83" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.contact" valueReference="84" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.force_max" valueReference="85" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.power_loss" valueReference="86" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.friction_force" valueReference="87" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.friction_coefficient_used" valueReference="88" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte" valueReference="89" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.force" valueReference="90" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.stiffness" valueReference="91" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ste" valueReference="92" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte_rms" valueReference="93" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.dte_pp" valueReference="94" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.contact" valueReference="95" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.force_max" valueReference="96" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.power_loss" valueReference="97" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.friction_force" valueReference="98" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.friction_coefficient_used" valueReference="99" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.fx" valueReference="100" description="force bearing right_pinion_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.fy" valueReference="101" description="force bearing right_pinion_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.fz" valueReference="102" description="force bearing right_pinion_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.power_loss" valueReference="103" description="mean power lost in bearing right_pinion_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.fx" valueReference="104" description="force bearing right_1_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.fy" valueReference="105" description="force bearing right_1_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.fz" valueReference="106" description="force bearing right_1_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.power_loss" valueReference="107" description="mean power lost in bearing right_1_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.fx" valueReference="108" description="force bearing right_2_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.fy" valueReference="109" description="force bearing right_2_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.fz" valueReference="110" description="force bearing right_2_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.power_loss" valueReference="111" description="mean power lost in bearing right_2_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.fx" valueReference="112" description="force bearing left_pinion_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.fy" valueReference="113" description="force bearing left_pinion_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.fz" valueReference="114" description="force bearing left_pinion_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.power_loss" valueReference="115" description="mean power lost in bearing left_pinion_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.fx" valueReference="116" description="force bearing left_1_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.fy" valueReference="117" description="force bearing left_1_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.fz" valueReference="118" description="force bearing left_1_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.power_loss" valueReference="119" description="mean power lost in bearing left_1_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.fx" valueReference="120" description="force bearing left_2_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.fy" valueReference="121" description="force bearing left_2_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.fz" valueReference="122" description="force bearing left_2_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.power_loss" valueReference="123" description="mean power lost in bearing left_2_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.fx" valueReference="124" description="force bearing output_support transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.fy" valueReference="125" description="force bearing output_support transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.fz" valueReference="126" description="force bearing output_support transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.power_loss" valueReference="127" description="mean power lost in bearing output_support over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.x" valueReference="128" description="translation of the body of gear right_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.y" valueReference="129" description="translation of the body of gear right_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.z" valueReference="130" description="translation of the body of gear right_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.speed" valueReference="131" description="speed of gear right_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.x" valueReference="132" description="translation of the body of gear right_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.y" valueReference="133" description="translation of the body of gear right_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.z" valueReference="134" description="translation of the body of gear right_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.speed" valueReference="135" description="speed of gear right_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.x" valueReference="136" description="translation of the body of gear right_1_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.y" valueReference="137" description="translation of the body of gear right_1_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.z" valueReference="138" description="translation of the body of gear right_1_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.speed" valueReference="139" description="speed of gear right_1_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.x" valueReference="140" description="translation of the body of gear right_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.y" valueReference="141" description="translation of the body of gear right_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.z" valueReference="142" description="translation of the body of gear right_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.speed" valueReference="143" description="speed of gear right_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.x" valueReference="144" description="translation of the body of gear right_2_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.y" valueReference="145" description="translation of the body of gear right_2_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.z" valueReference="146" description="translation of the body of gear right_2_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.speed" valueReference="147" description="speed of gear right_2_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.x" valueReference="148" description="translation of the body of gear left_pinion along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.y" valueReference="149" description="translation of the body of gear left_pinion along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.z" valueReference="150" description="translation of the body of gear left_pinion along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.speed" valueReference="151" description="speed of gear left_pinion" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.x" valueReference="152" description="translation of the body of gear left_1_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.y" valueReference="153" description="translation of the body of gear left_1_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.z" valueReference="154" description="translation of the body of gear left_1_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.speed" valueReference="155" description="speed of gear left_1_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.x" valueReference="156" description="translation of the body of gear left_1_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.y" valueReference="157" description="translation of the body of gear left_1_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.z" valueReference="158" description="translation of the body of gear left_1_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.speed" valueReference="159" description="speed of gear left_1_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.x" valueReference="160" description="translation of the body of gear left_2_spur along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.y" valueReference="161" description="translation of the body of gear left_2_spur along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.z" valueReference="162" description="translation of the body of gear left_2_spur along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.speed" valueReference="163" description="speed of gear left_2_spur" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.x" valueReference="164" description="translation of the body of gear left_2_helix along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.y" valueReference="165" description="translation of the body of gear left_2_helix along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.z" valueReference="166" description="translation of the body of gear left_2_helix along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.speed" valueReference="167" description="speed of gear left_2_helix" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="output.x" valueReference="168" description="translation of the body of gear output along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.y" valueReference="169" description="translation of the body of gear output along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.z" valueReference="170" description="translation of the body of gear output along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.speed" valueReference="171" description="speed of gear output" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_split.load_sharing" valueReference="172" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split.load_sharing_period" valueReference="173" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence.load_sharing" valueReference="174" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence.load_sharing_period" valueReference="175" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split.load_sharing" valueReference="176" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split.load_sharing_period" valueReference="177" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence.load_sharing" valueReference="178" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence.load_sharing_period" valueReference="179" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.power_loss" valueReference="180" description="mean power the whole train lost over the last communication step: teeth friction, bearing losses and every damper" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="train.efficiency" valueReference="181" description="1 - loss / (power the ports put in), means over the last communication step, whichever way the power flows: never above 1; the ports&apos; power out over in over whole mesh cycles of steady running; 0 while no power flows in or the stored energy pays the losses" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.heat" valueReference="182" description="heat the train&apos;s losses made since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="183" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="184" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="185" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="186" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="187" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="188" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="189" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="190" description="part with the largest share of the kinetic energy of mode 1: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="191" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="192" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="193" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="194" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="195" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="196" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="197" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="198" description="part with the largest share of the kinetic energy of mode 2: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="199" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="200" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="201" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="202" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="203" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="204" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="205" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="206" description="part with the largest share of the kinetic energy of mode 3: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="207" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="208" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="209" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="210" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="211" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="212" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="213" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="214" description="part with the largest share of the kinetic energy of mode 4: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="215" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="216" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="217" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="218" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="219" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="220" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="221" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="222" description="part with the largest share of the kinetic energy of mode 5: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="223" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="224" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="225" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="226" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="227" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="228" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="229" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="230" description="part with the largest share of the kinetic energy of mode 6: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="231" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="232" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="233" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="234" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="235" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="236" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="237" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="238" description="part with the largest share of the kinetic energy of mode 7: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="239" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="240" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="241" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="242" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="243" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="244" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="245" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="246" description="part with the largest share of the kinetic energy of mode 8: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="247" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="248" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="249" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="250" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="251" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="252" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="253" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="254" description="part with the largest share of the kinetic energy of mode 9: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="255" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="256" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="257" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="258" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="259" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="260" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="261" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="262" description="part with the largest share of the kinetic energy of mode 10: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="263" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="264" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="265" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="266" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="267" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="268" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="269" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="270" description="part with the largest share of the kinetic energy of mode 11: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="271" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="272" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="273" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="274" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="275" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="276" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="277" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="278" description="part with the largest share of the kinetic energy of mode 12: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="279" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="280" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="281" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="282" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="283" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="284" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="285" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="286" description="part with the largest share of the kinetic energy of mode 13: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="287" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="288" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="289" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="290" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="291" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="292" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="293" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="294" description="part with the largest share of the kinetic energy of mode 14: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].frequency" valueReference="295" description="natural frequency 15 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].torsional" valueReference="296" description="fraction of the kinetic energy of mode 15 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].lateral" valueReference="297" description="fraction of the kinetic energy of mode 15 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].axial" valueReference="298" description="fraction of the kinetic energy of mode 15 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].tilt" valueReference="299" description="fraction of the kinetic energy of mode 15 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].mesh_strain" valueReference="300" description="fraction of the strain energy of mode 15 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].bearing_strain" valueReference="301" description="fraction of the strain energy of mode 15 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].part" valueReference="302" description="part with the largest share of the kinetic energy of mode 15: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].frequency" valueReference="303" description="natural frequency 16 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].torsional" valueReference="304" description="fraction of the kinetic energy of mode 16 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].lateral" valueReference="305" description="fraction of the kinetic energy of mode 16 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].axial" valueReference="306" description="fraction of the kinetic energy of mode 16 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].tilt" valueReference="307" description="fraction of the kinetic energy of mode 16 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].mesh_strain" valueReference="308" description="fraction of the strain energy of mode 16 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].bearing_strain" valueReference="309" description="fraction of the strain energy of mode 16 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].part" valueReference="310" description="part with the largest share of the kinetic energy of mode 16: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].frequency" valueReference="311" description="natural frequency 17 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].torsional" valueReference="312" description="fraction of the kinetic energy of mode 17 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].lateral" valueReference="313" description="fraction of the kinetic energy of mode 17 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].axial" valueReference="314" description="fraction of the kinetic energy of mode 17 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].tilt" valueReference="315" description="fraction of the kinetic energy of mode 17 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].mesh_strain" valueReference="316" description="fraction of the strain energy of mode 17 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].bearing_strain" valueReference="317" description="fraction of the strain energy of mode 17 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].part" valueReference="318" description="part with the largest share of the kinetic energy of mode 17: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].frequency" valueReference="319" description="natural frequency 18 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].torsional" valueReference="320" description="fraction of the kinetic energy of mode 18 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].lateral" valueReference="321" description="fraction of the kinetic energy of mode 18 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].axial" valueReference="322" description="fraction of the kinetic energy of mode 18 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].tilt" valueReference="323" description="fraction of the kinetic energy of mode 18 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].mesh_strain" valueReference="324" description="fraction of the strain energy of mode 18 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].bearing_strain" valueReference="325" description="fraction of the strain energy of mode 18 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].part" valueReference="326" description="part with the largest share of the kinetic energy of mode 18: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].frequency" valueReference="327" description="natural frequency 19 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].torsional" valueReference="328" description="fraction of the kinetic energy of mode 19 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].lateral" valueReference="329" description="fraction of the kinetic energy of mode 19 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].axial" valueReference="330" description="fraction of the kinetic energy of mode 19 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].tilt" valueReference="331" description="fraction of the kinetic energy of mode 19 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].mesh_strain" valueReference="332" description="fraction of the strain energy of mode 19 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].bearing_strain" valueReference="333" description="fraction of the strain energy of mode 19 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].part" valueReference="334" description="part with the largest share of the kinetic energy of mode 19: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].frequency" valueReference="335" description="natural frequency 20 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].torsional" valueReference="336" description="fraction of the kinetic energy of mode 20 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].lateral" valueReference="337" description="fraction of the kinetic energy of mode 20 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].axial" valueReference="338" description="fraction of the kinetic energy of mode 20 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].tilt" valueReference="339" description="fraction of the kinetic energy of mode 20 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].mesh_strain" valueReference="340" description="fraction of the strain energy of mode 20 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].bearing_strain" valueReference="341" description="fraction of the strain energy of mode 20 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].part" valueReference="342" description="part with the largest share of the kinetic energy of mode 20: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].frequency" valueReference="343" description="natural frequency 21 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].torsional" valueReference="344" description="fraction of the kinetic energy of mode 21 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].lateral" valueReference="345" description="fraction of the kinetic energy of mode 21 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].axial" valueReference="346" description="fraction of the kinetic energy of mode 21 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].tilt" valueReference="347" description="fraction of the kinetic energy of mode 21 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].mesh_strain" valueReference="348" description="fraction of the strain energy of mode 21 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].bearing_strain" valueReference="349" description="fraction of the strain energy of mode 21 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].part" valueReference="350" description="part with the largest share of the kinetic energy of mode 21: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].frequency" valueReference="351" description="natural frequency 22 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].torsional" valueReference="352" description="fraction of the kinetic energy of mode 22 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].lateral" valueReference="353" description="fraction of the kinetic energy of mode 22 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].axial" valueReference="354" description="fraction of the kinetic energy of mode 22 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].tilt" valueReference="355" description="fraction of the kinetic energy of mode 22 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].mesh_strain" valueReference="356" description="fraction of the strain energy of mode 22 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].bearing_strain" valueReference="357" description="fraction of the strain energy of mode 22 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].part" valueReference="358" description="part with the largest share of the kinetic energy of mode 22: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].frequency" valueReference="359" description="natural frequency 23 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].torsional" valueReference="360" description="fraction of the kinetic energy of mode 23 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].lateral" valueReference="361" description="fraction of the kinetic energy of mode 23 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].axial" valueReference="362" description="fraction of the kinetic energy of mode 23 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].tilt" valueReference="363" description="fraction of the kinetic energy of mode 23 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].mesh_strain" valueReference="364" description="fraction of the strain energy of mode 23 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].bearing_strain" valueReference="365" description="fraction of the strain energy of mode 23 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].part" valueReference="366" description="part with the largest share of the kinetic energy of mode 23: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].frequency" valueReference="367" description="natural frequency 24 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].torsional" valueReference="368" description="fraction of the kinetic energy of mode 24 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].lateral" valueReference="369" description="fraction of the kinetic energy of mode 24 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].axial" valueReference="370" description="fraction of the kinetic energy of mode 24 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].tilt" valueReference="371" description="fraction of the kinetic energy of mode 24 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].mesh_strain" valueReference="372" description="fraction of the strain energy of mode 24 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].bearing_strain" valueReference="373" description="fraction of the strain energy of mode 24 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].part" valueReference="374" description="part with the largest share of the kinetic energy of mode 24: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].frequency" valueReference="375" description="natural frequency 25 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].torsional" valueReference="376" description="fraction of the kinetic energy of mode 25 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].lateral" valueReference="377" description="fraction of the kinetic energy of mode 25 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].axial" valueReference="378" description="fraction of the kinetic energy of mode 25 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].tilt" valueReference="379" description="fraction of the kinetic energy of mode 25 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].mesh_strain" valueReference="380" description="fraction of the strain energy of mode 25 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].bearing_strain" valueReference="381" description="fraction of the strain energy of mode 25 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].part" valueReference="382" description="part with the largest share of the kinetic energy of mode 25: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].frequency" valueReference="383" description="natural frequency 26 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].torsional" valueReference="384" description="fraction of the kinetic energy of mode 26 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].lateral" valueReference="385" description="fraction of the kinetic energy of mode 26 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].axial" valueReference="386" description="fraction of the kinetic energy of mode 26 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].tilt" valueReference="387" description="fraction of the kinetic energy of mode 26 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].mesh_strain" valueReference="388" description="fraction of the strain energy of mode 26 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].bearing_strain" valueReference="389" description="fraction of the strain energy of mode 26 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].part" valueReference="390" description="part with the largest share of the kinetic energy of mode 26: 1 = right_pinion, 2 = right_1_spur, 3 = right_1_helix, 4 = right_2_spur, 5 = right_2_helix, 6 = left_pinion, 7 = left_1_spur, 8 = left_1_helix, 9 = left_2_spur, 10 = left_2_helix, 11 = output, 12 = right_input, 13 = left_input, 14 = rotor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.base_radius" valueReference="391" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.base_radius" valueReference="392" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.base_radius" valueReference="393" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.base_radius" valueReference="394" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.base_radius" valueReference="395" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.base_radius" valueReference="396" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.base_radius" valueReference="397" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.base_radius" valueReference="398" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.base_radius" valueReference="399" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.base_radius" valueReference="400" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="output.base_radius" valueReference="401" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.base_helix_angle" valueReference="402" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.contact_ratio" valueReference="403" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.transverse_contact_ratio" valueReference="404" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.overlap_ratio" valueReference="405" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.working_pressure_angle" valueReference="406" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.base_helix_angle" valueReference="407" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.contact_ratio" valueReference="408" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.transverse_contact_ratio" valueReference="409" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.overlap_ratio" valueReference="410" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.working_pressure_angle" valueReference="411" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.base_helix_angle" valueReference="412" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.contact_ratio" valueReference="413" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.transverse_contact_ratio" valueReference="414" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.overlap_ratio" valueReference="415" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.working_pressure_angle" valueReference="416" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.base_helix_angle" valueReference="417" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.contact_ratio" valueReference="418" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.transverse_contact_ratio" valueReference="419" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.overlap_ratio" valueReference="420" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.working_pressure_angle" valueReference="421" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.base_helix_angle" valueReference="422" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.contact_ratio" valueReference="423" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.transverse_contact_ratio" valueReference="424" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.overlap_ratio" valueReference="425" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.working_pressure_angle" valueReference="426" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.base_helix_angle" valueReference="427" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.contact_ratio" valueReference="428" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.transverse_contact_ratio" valueReference="429" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.overlap_ratio" valueReference="430" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.working_pressure_angle" valueReference="431" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.base_helix_angle" valueReference="432" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.contact_ratio" valueReference="433" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.transverse_contact_ratio" valueReference="434" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.overlap_ratio" valueReference="435" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.working_pressure_angle" valueReference="436" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.base_helix_angle" valueReference="437" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.contact_ratio" valueReference="438" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.transverse_contact_ratio" valueReference="439" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.overlap_ratio" valueReference="440" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.working_pressure_angle" valueReference="441" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.teeth" valueReference="442" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="31"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.normal_module" valueReference="443" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.normal_pressure_angle" valueReference="444" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.helix_angle" valueReference="445" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.face_width" valueReference="446" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.profile_shift" valueReference="447" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.addendum_coefficient" valueReference="448" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.dedendum_coefficient" valueReference="449" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.mass" valueReference="450" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion.inertia" valueReference="451" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.teeth" valueReference="452" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.normal_module" valueReference="453" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.normal_pressure_angle" valueReference="454" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.helix_angle" valueReference="455" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.face_width" valueReference="456" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.profile_shift" valueReference="457" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.addendum_coefficient" valueReference="458" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.dedendum_coefficient" valueReference="459" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.mass" valueReference="460" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_spur.inertia" valueReference="461" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.teeth" valueReference="462" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.normal_module" valueReference="463" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.normal_pressure_angle" valueReference="464" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.helix_angle" valueReference="465" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.face_width" valueReference="466" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.profile_shift" valueReference="467" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.addendum_coefficient" valueReference="468" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.dedendum_coefficient" valueReference="469" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.mass" valueReference="470" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_helix.inertia" valueReference="471" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.teeth" valueReference="472" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.normal_module" valueReference="473" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.normal_pressure_angle" valueReference="474" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.helix_angle" valueReference="475" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.face_width" valueReference="476" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.profile_shift" valueReference="477" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.addendum_coefficient" valueReference="478" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.dedendum_coefficient" valueReference="479" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.mass" valueReference="480" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_spur.inertia" valueReference="481" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.teeth" valueReference="482" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.normal_module" valueReference="483" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.normal_pressure_angle" valueReference="484" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.helix_angle" valueReference="485" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.face_width" valueReference="486" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.profile_shift" valueReference="487" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.addendum_coefficient" valueReference="488" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.dedendum_coefficient" valueReference="489" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.mass" valueReference="490" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_helix.inertia" valueReference="491" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.teeth" valueReference="492" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="31"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.normal_module" valueReference="493" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.normal_pressure_angle" valueReference="494" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.helix_angle" valueReference="495" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.face_width" valueReference="496" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.profile_shift" valueReference="497" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.addendum_coefficient" valueReference="498" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.dedendum_coefficient" valueReference="499" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.mass" valueReference="500" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion.inertia" valueReference="501" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.teeth" valueReference="502" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.normal_module" valueReference="503" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.normal_pressure_angle" valueReference="504" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.helix_angle" valueReference="505" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.face_width" valueReference="506" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.profile_shift" valueReference="507" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.addendum_coefficient" valueReference="508" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.dedendum_coefficient" valueReference="509" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.mass" valueReference="510" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_spur.inertia" valueReference="511" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.teeth" valueReference="512" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.normal_module" valueReference="513" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.normal_pressure_angle" valueReference="514" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.helix_angle" valueReference="515" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.face_width" valueReference="516" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.profile_shift" valueReference="517" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.addendum_coefficient" valueReference="518" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.dedendum_coefficient" valueReference="519" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.mass" valueReference="520" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_helix.inertia" valueReference="521" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.teeth" valueReference="522" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="98"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.normal_module" valueReference="523" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0035"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.normal_pressure_angle" valueReference="524" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.39269908169872414"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.helix_angle" valueReference="525" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.face_width" valueReference="526" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.048"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.profile_shift" valueReference="527" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.addendum_coefficient" valueReference="528" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.dedendum_coefficient" valueReference="529" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.mass" valueReference="530" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_spur.inertia" valueReference="531" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.teeth" valueReference="532" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.normal_module" valueReference="533" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.normal_pressure_angle" valueReference="534" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.helix_angle" valueReference="535" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.face_width" valueReference="536" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.profile_shift" valueReference="537" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.addendum_coefficient" valueReference="538" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.dedendum_coefficient" valueReference="539" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.mass" valueReference="540" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_helix.inertia" valueReference="541" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="output.teeth" valueReference="542" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="215"/>
    </ScalarVariable>
    <ScalarVariable name="output.normal_module" valueReference="543" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.00394"/>
    </ScalarVariable>
    <ScalarVariable name="output.normal_pressure_angle" valueReference="544" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="output.helix_angle" valueReference="545" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="output.face_width" valueReference="546" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="output.profile_shift" valueReference="547" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output.addendum_coefficient" valueReference="548" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="output.dedendum_coefficient" valueReference="549" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="output.mass" valueReference="550" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="output.inertia" valueReference="551" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.kx" valueReference="552" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.ky" valueReference="553" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.damping_ratio" valueReference="554" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.drag_torque" valueReference="555" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.friction_coefficient" valueReference="556" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_pinion_support.mean_diameter" valueReference="557" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.kx" valueReference="558" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.ky" valueReference="559" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.damping_ratio" valueReference="560" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.drag_torque" valueReference="561" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.friction_coefficient" valueReference="562" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_support.mean_diameter" valueReference="563" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.kx" valueReference="564" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.ky" valueReference="565" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.damping_ratio" valueReference="566" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.drag_torque" valueReference="567" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.friction_coefficient" valueReference="568" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_support.mean_diameter" valueReference="569" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.kx" valueReference="570" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.ky" valueReference="571" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.damping_ratio" valueReference="572" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.drag_torque" valueReference="573" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.friction_coefficient" valueReference="574" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_pinion_support.mean_diameter" valueReference="575" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.kx" valueReference="576" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.ky" valueReference="577" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.damping_ratio" valueReference="578" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.drag_torque" valueReference="579" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.friction_coefficient" valueReference="580" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_support.mean_diameter" valueReference="581" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.kx" valueReference="582" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.ky" valueReference="583" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.damping_ratio" valueReference="584" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.drag_torque" valueReference="585" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.friction_coefficient" valueReference="586" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_support.mean_diameter" valueReference="587" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.kx" valueReference="588" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.ky" valueReference="589" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.damping_ratio" valueReference="590" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.drag_torque" valueReference="591" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.friction_coefficient" valueReference="592" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="output_support.mean_diameter" valueReference="593" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_shaft.k" valueReference="594" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_1_shaft.damping_ratio" valueReference="595" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_shaft.k" valueReference="596" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="right_2_shaft.damping_ratio" valueReference="597" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_shaft.k" valueReference="598" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_1_shaft.damping_ratio" valueReference="599" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_shaft.k" valueReference="600" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="left_2_shaft.damping_ratio" valueReference="601" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.installation_angle" valueReference="602" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="2.229666846069016"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.center_distance" valueReference="603" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.k_mean" valueReference="604" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.k_scale" valueReference="605" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ripple_scale" valueReference="606" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_scale" valueReference="607" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_amplitude" valueReference="608" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.te_phase" valueReference="609" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.ste_mean" valueReference="610" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.damping_ratio" valueReference="611" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.backlash" valueReference="612" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.friction_coefficient" valueReference="613" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.oil_viscosity" valueReference="614" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.roughness" valueReference="615" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.lubricant_factor" valueReference="616" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_1.phase" valueReference="617" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.installation_angle" valueReference="618" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="4.053518461110571"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.center_distance" valueReference="619" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.k_mean" valueReference="620" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.k_scale" valueReference="621" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ripple_scale" valueReference="622" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_scale" valueReference="623" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_amplitude" valueReference="624" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.te_phase" valueReference="625" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.ste_mean" valueReference="626" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.damping_ratio" valueReference="627" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.backlash" valueReference="628" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.friction_coefficient" valueReference="629" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.oil_viscosity" valueReference="630" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.roughness" valueReference="631" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.lubricant_factor" valueReference="632" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_split_2.phase" valueReference="633" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.installation_angle" valueReference="634" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.9119258075207771"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.center_distance" valueReference="635" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.k_mean" valueReference="636" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.k_scale" valueReference="637" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ripple_scale" valueReference="638" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_scale" valueReference="639" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_amplitude" valueReference="640" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.te_phase" valueReference="641" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.ste_mean" valueReference="642" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.damping_ratio" valueReference="643" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.backlash" valueReference="644" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.friction_coefficient" valueReference="645" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.oil_viscosity" valueReference="646" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.roughness" valueReference="647" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.lubricant_factor" valueReference="648" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_1.phase" valueReference="649" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.installation_angle" valueReference="650" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="5.371259499658809"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.center_distance" valueReference="651" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.k_mean" valueReference="652" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.k_scale" valueReference="653" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ripple_scale" valueReference="654" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_scale" valueReference="655" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_amplitude" valueReference="656" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.te_phase" valueReference="657" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.ste_mean" valueReference="658" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.damping_ratio" valueReference="659" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.backlash" valueReference="660" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.friction_coefficient" valueReference="661" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.oil_viscosity" valueReference="662" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.roughness" valueReference="663" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.lubricant_factor" valueReference="664" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_split_2.phase" valueReference="665" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.installation_angle" valueReference="666" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="3.4775772612449614"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.center_distance" valueReference="667" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.k_mean" valueReference="668" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.k_scale" valueReference="669" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ripple_scale" valueReference="670" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_scale" valueReference="671" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_amplitude" valueReference="672" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.te_phase" valueReference="673" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.ste_mean" valueReference="674" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.damping_ratio" valueReference="675" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.backlash" valueReference="676" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.friction_coefficient" valueReference="677" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.oil_viscosity" valueReference="678" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.roughness" valueReference="679" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.lubricant_factor" valueReference="680" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_1.phase" valueReference="681" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.installation_angle" valueReference="682" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="2.805608045934625"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.center_distance" valueReference="683" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.k_mean" valueReference="684" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.k_scale" valueReference="685" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ripple_scale" valueReference="686" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_scale" valueReference="687" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_amplitude" valueReference="688" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.te_phase" valueReference="689" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.ste_mean" valueReference="690" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.damping_ratio" valueReference="691" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.backlash" valueReference="692" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.friction_coefficient" valueReference="693" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.oil_viscosity" valueReference="694" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.roughness" valueReference="695" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.lubricant_factor" valueReference="696" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_confluence_2.phase" valueReference="697" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.installation_angle" valueReference="698" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="5.947200699524418"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.center_distance" valueReference="699" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.k_mean" valueReference="700" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.k_scale" valueReference="701" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ripple_scale" valueReference="702" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_scale" valueReference="703" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_amplitude" valueReference="704" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.te_phase" valueReference="705" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.ste_mean" valueReference="706" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.damping_ratio" valueReference="707" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.backlash" valueReference="708" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.friction_coefficient" valueReference="709" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.oil_viscosity" valueReference="710" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.roughness" valueReference="711" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.lubricant_factor" valueReference="712" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_1.phase" valueReference="713" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.installation_angle" valueReference="714" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0.3359846076551684"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.center_distance" valueReference="715" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.k_mean" valueReference="716" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.k_scale" valueReference="717" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ripple_scale" valueReference="718" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_scale" valueReference="719" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_amplitude" valueReference="720" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.te_phase" valueReference="721" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.ste_mean" valueReference="722" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.damping_ratio" valueReference="723" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.backlash" valueReference="724" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.friction_coefficient" valueReference="725" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.oil_viscosity" valueReference="726" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.roughness" valueReference="727" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.lubricant_factor" valueReference="728" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="left_confluence_2.phase" valueReference="729" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.shaft_k" valueReference="730" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.shaft_damping_ratio" valueReference="731" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.shaft_k" valueReference="732" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.shaft_damping_ratio" valueReference="733" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.inertia" valueReference="734" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.shaft_k" valueReference="735" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.shaft_damping_ratio" valueReference="736" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="737" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="738" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings), 3 ARK4(3)6L implicit-explicit (the mean-stiffness system implicit: for trains whose stiff modes set the step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="right_input.reaction_torque" valueReference="739" description="torque the train applies through port right_input to what drives it, -right_input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of right_input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="left_input.reaction_torque" valueReference="740" description="torque the train applies through port left_input to what drives it, -left_input.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of left_input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.shaft_torque" valueReference="741" description="torque the shaft of torque-driven port rotor applies to the train, in the sense of rotor.torque: the input torque less what the port node&apos;s inertia takes (a motor&apos;s shaft torque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="" dependenciesKind=""/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="" dependenciesKind=""/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="" dependenciesKind=""/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="" dependenciesKind=""/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="" dependenciesKind=""/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="" dependenciesKind=""/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="" dependenciesKind=""/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="" dependenciesKind=""/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="" dependenciesKind=""/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="" dependenciesKind=""/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="" dependenciesKind=""/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="" dependenciesKind=""/>
      <Unknown index="110" dependencies="" dependenciesKind=""/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="" dependenciesKind=""/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="" dependenciesKind=""/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="" dependenciesKind=""/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="" dependenciesKind=""/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="" dependenciesKind=""/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="" dependenciesKind=""/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="" dependenciesKind=""/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="" dependenciesKind=""/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="" dependenciesKind=""/>
      <Unknown index="142" dependencies="" dependenciesKind=""/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="" dependenciesKind=""/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="" dependenciesKind=""/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="" dependenciesKind=""/>
      <Unknown index="153" dependencies="" dependenciesKind=""/>
      <Unknown index="154" dependencies="" dependenciesKind=""/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="" dependenciesKind=""/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="" dependenciesKind=""/>
      <Unknown index="164" dependencies="" dependenciesKind=""/>
      <Unknown index="165" dependencies="" dependenciesKind=""/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="" dependenciesKind=""/>
      <Unknown index="168" dependencies="" dependenciesKind=""/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="" dependenciesKind=""/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="740" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="741" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="742" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="1 5 9" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="14" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="" dependenciesKind=""/>
      <Unknown index="50" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="54" dependencies="" dependenciesKind=""/>
      <Unknown index="55" dependencies="" dependenciesKind=""/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="58" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="" dependenciesKind=""/>
      <Unknown index="66" dependencies="" dependenciesKind=""/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="" dependenciesKind=""/>
      <Unknown index="72" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="" dependenciesKind=""/>
      <Unknown index="77" dependencies="" dependenciesKind=""/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="" dependenciesKind=""/>
      <Unknown index="83" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="" dependenciesKind=""/>
      <Unknown index="88" dependencies="" dependenciesKind=""/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="" dependenciesKind=""/>
      <Unknown index="94" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="98" dependencies="" dependenciesKind=""/>
      <Unknown index="99" dependencies="" dependenciesKind=""/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="102" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="" dependenciesKind=""/>
      <Unknown index="105" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="107" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="108" dependencies="" dependenciesKind=""/>
      <Unknown index="109" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="110" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="111" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="112" dependencies="" dependenciesKind=""/>
      <Unknown index="113" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="114" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="118" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="119" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="120" dependencies="" dependenciesKind=""/>
      <Unknown index="121" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="122" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="123" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="126" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="127" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="130" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="131" dependencies="" dependenciesKind=""/>
      <Unknown index="132" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="133" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="134" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="137" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="138" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="141" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="142" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="143" dependencies="" dependenciesKind=""/>
      <Unknown index="144" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="145" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="146" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="149" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="150" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="153" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="154" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="157" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="158" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="161" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="162" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="163" dependencies="" dependenciesKind=""/>
      <Unknown index="164" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="165" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="166" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="167" dependencies="" dependenciesKind=""/>
      <Unknown index="168" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="169" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="170" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="" dependenciesKind=""/>
      <Unknown index="175" dependencies="" dependenciesKind=""/>
      <Unknown index="176" dependencies="" dependenciesKind=""/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="" dependenciesKind=""/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="" dependenciesKind=""/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="" dependenciesKind=""/>
      <Unknown index="186" dependencies="" dependenciesKind=""/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="188" dependencies="" dependenciesKind=""/>
      <Unknown index="189" dependencies="" dependenciesKind=""/>
      <Unknown index="190" dependencies="" dependenciesKind=""/>
      <Unknown index="191" dependencies="" dependenciesKind=""/>
      <Unknown index="192" dependencies="" dependenciesKind=""/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="" dependenciesKind=""/>
      <Unknown index="195" dependencies="" dependenciesKind=""/>
      <Unknown index="196" dependencies="" dependenciesKind=""/>
      <Unknown index="197" dependencies="" dependenciesKind=""/>
      <Unknown index="198" dependencies="" dependenciesKind=""/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="" dependenciesKind=""/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="" dependenciesKind=""/>
      <Unknown index="203" dependencies="" dependenciesKind=""/>
      <Unknown index="204" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="" dependenciesKind=""/>
      <Unknown index="208" dependencies="" dependenciesKind=""/>
      <Unknown index="209" dependencies="" dependenciesKind=""/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="" dependenciesKind=""/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="" dependenciesKind=""/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="" dependenciesKind=""/>
      <Unknown index="219" dependencies="" dependenciesKind=""/>
      <Unknown index="220" dependencies="" dependenciesKind=""/>
      <Unknown index="221" dependencies="" dependenciesKind=""/>
      <Unknown index="222" dependencies="" dependenciesKind=""/>
      <Unknown index="223" dependencies="" dependenciesKind=""/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="" dependenciesKind=""/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="" dependenciesKind=""/>
      <Unknown index="230" dependencies="" dependenciesKind=""/>
      <Unknown index="231" dependencies="" dependenciesKind=""/>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="" dependenciesKind=""/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
      <Unknown index="236" dependencies="" dependenciesKind=""/>
      <Unknown index="237" dependencies="" dependenciesKind=""/>
      <Unknown index="238" dependencies="" dependenciesKind=""/>
      <Unknown index="239" dependencies="" dependenciesKind=""/>
      <Unknown index="240" dependencies="" dependenciesKind=""/>
      <Unknown index="241" dependencies="" dependenciesKind=""/>
      <Unknown index="242" dependencies="" dependenciesKind=""/>
      <Unknown index="243" dependencies="" dependenciesKind=""/>
      <Unknown index="244" dependencies="" dependenciesKind=""/>
      <Unknown index="245" dependencies="" dependenciesKind=""/>
      <Unknown index="246" dependencies="" dependenciesKind=""/>
      <Unknown index="247" dependencies="" dependenciesKind=""/>
      <Unknown index="248" dependencies="" dependenciesKind=""/>
      <Unknown index="249" dependencies="" dependenciesKind=""/>
      <Unknown index="250" dependencies="" dependenciesKind=""/>
      <Unknown index="251" dependencies="" dependenciesKind=""/>
      <Unknown index="252" dependencies="" dependenciesKind=""/>
      <Unknown index="253" dependencies="" dependenciesKind=""/>
      <Unknown index="254" dependencies="" dependenciesKind=""/>
      <Unknown index="255" dependencies="" dependenciesKind=""/>
      <Unknown index="256" dependencies="" dependenciesKind=""/>
      <Unknown index="257" dependencies="" dependenciesKind=""/>
      <Unknown index="258" dependencies="" dependenciesKind=""/>
      <Unknown index="259" dependencies="" dependenciesKind=""/>
      <Unknown index="260" dependencies="" dependenciesKind=""/>
      <Unknown index="261" dependencies="" dependenciesKind=""/>
      <Unknown index="262" dependencies="" dependenciesKind=""/>
      <Unknown index="263" dependencies="" dependenciesKind=""/>
      <Unknown index="264" dependencies="" dependenciesKind=""/>
      <Unknown index="265" dependencies="" dependenciesKind=""/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
      <Unknown index="267" dependencies="" dependenciesKind=""/>
      <Unknown index="268" dependencies="" dependenciesKind=""/>
      <Unknown index="269" dependencies="" dependenciesKind=""/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="271" dependencies="" dependenciesKind=""/>
      <Unknown index="272" dependencies="" dependenciesKind=""/>
      <Unknown index="273" dependencies="" dependenciesKind=""/>
      <Unknown index="274" dependencies="" dependenciesKind=""/>
      <Unknown index="275" dependencies="" dependenciesKind=""/>
      <Unknown index="276" dependencies="" dependenciesKind=""/>
      <Unknown index="277" dependencies="" dependenciesKind=""/>
      <Unknown index="278" dependencies="" dependenciesKind=""/>
      <Unknown index="279" dependencies="" dependenciesKind=""/>
      <Unknown index="280" dependencies="" dependenciesKind=""/>
      <Unknown index="281" dependencies="" dependenciesKind=""/>
      <Unknown index="282" dependencies="" dependenciesKind=""/>
      <Unknown index="283" dependencies="" dependenciesKind=""/>
      <Unknown index="284" dependencies="" dependenciesKind=""/>
      <Unknown index="285" dependencies="" dependenciesKind=""/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="" dependenciesKind=""/>
      <Unknown index="288" dependencies="" dependenciesKind=""/>
      <Unknown index="289" dependencies="" dependenciesKind=""/>
      <Unknown index="290" dependencies="" dependenciesKind=""/>
      <Unknown index="291" dependencies="" dependenciesKind=""/>
      <Unknown index="292" dependencies="" dependenciesKind=""/>
      <Unknown index="293" dependencies="" dependenciesKind=""/>
      <Unknown index="294" dependencies="" dependenciesKind=""/>
      <Unknown index="295" dependencies="" dependenciesKind=""/>
      <Unknown index="296" dependencies="" dependenciesKind=""/>
      <Unknown index="297" dependencies="" dependenciesKind=""/>
      <Unknown index="298" dependencies="" dependenciesKind=""/>
      <Unknown index="299" dependencies="" dependenciesKind=""/>
      <Unknown index="300" dependencies="" dependenciesKind=""/>
      <Unknown index="301" dependencies="" dependenciesKind=""/>
      <Unknown index="302" dependencies="" dependenciesKind=""/>
      <Unknown index="303" dependencies="" dependenciesKind=""/>
      <Unknown index="304" dependencies="" dependenciesKind=""/>
      <Unknown index="305" dependencies="" dependenciesKind=""/>
      <Unknown index="306" dependencies="" dependenciesKind=""/>
      <Unknown index="307" dependencies="" dependenciesKind=""/>
      <Unknown index="308" dependencies="" dependenciesKind=""/>
      <Unknown index="309" dependencies="" dependenciesKind=""/>
      <Unknown index="310" dependencies="" dependenciesKind=""/>
      <Unknown index="311" dependencies="" dependenciesKind=""/>
      <Unknown index="312" dependencies="" dependenciesKind=""/>
      <Unknown index="313" dependencies="" dependenciesKind=""/>
      <Unknown index="314" dependencies="" dependenciesKind=""/>
      <Unknown index="315" dependencies="" dependenciesKind=""/>
      <Unknown index="316" dependencies="" dependenciesKind=""/>
      <Unknown index="317" dependencies="" dependenciesKind=""/>
      <Unknown index="318" dependencies="" dependenciesKind=""/>
      <Unknown index="319" dependencies="" dependenciesKind=""/>
      <Unknown index="320" dependencies="" dependenciesKind=""/>
      <Unknown index="321" dependencies="" dependenciesKind=""/>
      <Unknown index="322" dependencies="" dependenciesKind=""/>
      <Unknown index="323" dependencies="" dependenciesKind=""/>
      <Unknown index="324" dependencies="" dependenciesKind=""/>
      <Unknown index="325" dependencies="" dependenciesKind=""/>
      <Unknown index="326" dependencies="" dependenciesKind=""/>
      <Unknown index="327" dependencies="" dependenciesKind=""/>
      <Unknown index="328" dependencies="" dependenciesKind=""/>
      <Unknown index="329" dependencies="" dependenciesKind=""/>
      <Unknown index="330" dependencies="" dependenciesKind=""/>
      <Unknown index="331" dependencies="" dependenciesKind=""/>
      <Unknown index="332" dependencies="" dependenciesKind=""/>
      <Unknown index="333" dependencies="" dependenciesKind=""/>
      <Unknown index="334" dependencies="" dependenciesKind=""/>
      <Unknown index="335" dependencies="" dependenciesKind=""/>
      <Unknown index="336" dependencies="" dependenciesKind=""/>
      <Unknown index="337" dependencies="" dependenciesKind=""/>
      <Unknown index="338" dependencies="" dependenciesKind=""/>
      <Unknown index="339" dependencies="" dependenciesKind=""/>
      <Unknown index="340" dependencies="" dependenciesKind=""/>
      <Unknown index="341" dependencies="" dependenciesKind=""/>
      <Unknown index="342" dependencies="" dependenciesKind=""/>
      <Unknown index="343" dependencies="" dependenciesKind=""/>
      <Unknown index="344" dependencies="" dependenciesKind=""/>
      <Unknown index="345" dependencies="" dependenciesKind=""/>
      <Unknown index="346" dependencies="" dependenciesKind=""/>
      <Unknown index="347" dependencies="" dependenciesKind=""/>
      <Unknown index="348" dependencies="" dependenciesKind=""/>
      <Unknown index="349" dependencies="" dependenciesKind=""/>
      <Unknown index="350" dependencies="" dependenciesKind=""/>
      <Unknown index="351" dependencies="" dependenciesKind=""/>
      <Unknown index="352" dependencies="" dependenciesKind=""/>
      <Unknown index="353" dependencies="" dependenciesKind=""/>
      <Unknown index="354" dependencies="" dependenciesKind=""/>
      <Unknown index="355" dependencies="" dependenciesKind=""/>
      <Unknown index="356" dependencies="" dependenciesKind=""/>
      <Unknown index="357" dependencies="" dependenciesKind=""/>
      <Unknown index="358" dependencies="" dependenciesKind=""/>
      <Unknown index="359" dependencies="" dependenciesKind=""/>
      <Unknown index="360" dependencies="" dependenciesKind=""/>
      <Unknown index="361" dependencies="" dependenciesKind=""/>
      <Unknown index="362" dependencies="" dependenciesKind=""/>
      <Unknown index="363" dependencies="" dependenciesKind=""/>
      <Unknown index="364" dependencies="" dependenciesKind=""/>
      <Unknown index="365" dependencies="" dependenciesKind=""/>
      <Unknown index="366" dependencies="" dependenciesKind=""/>
      <Unknown index="367" dependencies="" dependenciesKind=""/>
      <Unknown index="368" dependencies="" dependenciesKind=""/>
      <Unknown index="369" dependencies="" dependenciesKind=""/>
      <Unknown index="370" dependencies="" dependenciesKind=""/>
      <Unknown index="371" dependencies="" dependenciesKind=""/>
      <Unknown index="372" dependencies="" dependenciesKind=""/>
      <Unknown index="373" dependencies="" dependenciesKind=""/>
      <Unknown index="374" dependencies="" dependenciesKind=""/>
      <Unknown index="375" dependencies="" dependenciesKind=""/>
      <Unknown index="376" dependencies="" dependenciesKind=""/>
      <Unknown index="377" dependencies="" dependenciesKind=""/>
      <Unknown index="378" dependencies="" dependenciesKind=""/>
      <Unknown index="379" dependencies="" dependenciesKind=""/>
      <Unknown index="380" dependencies="" dependenciesKind=""/>
      <Unknown index="381" dependencies="" dependenciesKind=""/>
      <Unknown index="382" dependencies="" dependenciesKind=""/>
      <Unknown index="383" dependencies="" dependenciesKind=""/>
      <Unknown index="384" dependencies="" dependenciesKind=""/>
      <Unknown index="385" dependencies="" dependenciesKind=""/>
      <Unknown index="386" dependencies="" dependenciesKind=""/>
      <Unknown index="387" dependencies="" dependenciesKind=""/>
      <Unknown index="388" dependencies="" dependenciesKind=""/>
      <Unknown index="389" dependencies="" dependenciesKind=""/>
      <Unknown index="390" dependencies="" dependenciesKind=""/>
      <Unknown index="391" dependencies="" dependenciesKind=""/>
      <Unknown index="392" dependencies="" dependenciesKind=""/>
      <Unknown index="393" dependencies="" dependenciesKind=""/>
      <Unknown index="394" dependencies="" dependenciesKind=""/>
      <Unknown index="395" dependencies="" dependenciesKind=""/>
      <Unknown index="396" dependencies="" dependenciesKind=""/>
      <Unknown index="397" dependencies="" dependenciesKind=""/>
      <Unknown index="398" dependencies="" dependenciesKind=""/>
      <Unknown index="399" dependencies="" dependenciesKind=""/>
      <Unknown index="400" dependencies="" dependenciesKind=""/>
      <Unknown index="401" dependencies="" dependenciesKind=""/>
      <Unknown index="402" dependencies="" dependenciesKind=""/>
      <Unknown index="403" dependencies="" dependenciesKind=""/>
      <Unknown index="404" dependencies="" dependenciesKind=""/>
      <Unknown index="405" dependencies="" dependenciesKind=""/>
      <Unknown index="406" dependencies="" dependenciesKind=""/>
      <Unknown index="407" dependencies="" dependenciesKind=""/>
      <Unknown index="408" dependencies="" dependenciesKind=""/>
      <Unknown index="409" dependencies="" dependenciesKind=""/>
      <Unknown index="410" dependencies="" dependenciesKind=""/>
      <Unknown index="411" dependencies="" dependenciesKind=""/>
      <Unknown index="412" dependencies="" dependenciesKind=""/>
      <Unknown index="413" dependencies="" dependenciesKind=""/>
      <Unknown index="414" dependencies="" dependenciesKind=""/>
      <Unknown index="415" dependencies="" dependenciesKind=""/>
      <Unknown index="416" dependencies="" dependenciesKind=""/>
      <Unknown index="417" dependencies="" dependenciesKind=""/>
      <Unknown index="418" dependencies="" dependenciesKind=""/>
      <Unknown index="419" dependencies="" dependenciesKind=""/>
      <Unknown index="420" dependencies="" dependenciesKind=""/>
      <Unknown index="421" dependencies="" dependenciesKind=""/>
      <Unknown index="422" dependencies="" dependenciesKind=""/>
      <Unknown index="423" dependencies="" dependenciesKind=""/>
      <Unknown index="424" dependencies="" dependenciesKind=""/>
      <Unknown index="425" dependencies="" dependenciesKind=""/>
      <Unknown index="426" dependencies="" dependenciesKind=""/>
      <Unknown index="427" dependencies="" dependenciesKind=""/>
      <Unknown index="428" dependencies="" dependenciesKind=""/>
      <Unknown index="429" dependencies="" dependenciesKind=""/>
      <Unknown index="430" dependencies="" dependenciesKind=""/>
      <Unknown index="431" dependencies="" dependenciesKind=""/>
      <Unknown index="432" dependencies="" dependenciesKind=""/>
      <Unknown index="433" dependencies="" dependenciesKind=""/>
      <Unknown index="434" dependencies="" dependenciesKind=""/>
      <Unknown index="435" dependencies="" dependenciesKind=""/>
      <Unknown index="436" dependencies="" dependenciesKind=""/>
      <Unknown index="437" dependencies="" dependenciesKind=""/>
      <Unknown index="438" dependencies="" dependenciesKind=""/>
      <Unknown index="439" dependencies="" dependenciesKind=""/>
      <Unknown index="440" dependencies="" dependenciesKind=""/>
      <Unknown index="441" dependencies="" dependenciesKind=""/>
      <Unknown index="442" dependencies="" dependenciesKind=""/>
      <Unknown index="451" dependencies="" dependenciesKind=""/>
      <Unknown index="452" dependencies="" dependenciesKind=""/>
      <Unknown index="461" dependencies="" dependenciesKind=""/>
      <Unknown index="462" dependencies="" dependenciesKind=""/>
      <Unknown index="471" dependencies="" dependenciesKind=""/>
      <Unknown index="472" dependencies="" dependenciesKind=""/>
      <Unknown index="481" dependencies="" dependenciesKind=""/>
      <Unknown index="482" dependencies="" dependenciesKind=""/>
      <Unknown index="491" dependencies="" dependenciesKind=""/>
      <Unknown index="492" dependencies="" dependenciesKind=""/>
      <Unknown index="501" dependencies="" dependenciesKind=""/>
      <Unknown index="502" dependencies="" dependenciesKind=""/>
      <Unknown index="511" dependencies="" dependenciesKind=""/>
      <Unknown index="512" dependencies="" dependenciesKind=""/>
      <Unknown index="521" dependencies="" dependenciesKind=""/>
      <Unknown index="522" dependencies="" dependenciesKind=""/>
      <Unknown index="531" dependencies="" dependenciesKind=""/>
      <Unknown index="532" dependencies="" dependenciesKind=""/>
      <Unknown index="541" dependencies="" dependenciesKind=""/>
      <Unknown index="542" dependencies="" dependenciesKind=""/>
      <Unknown index="551" dependencies="" dependenciesKind=""/>
      <Unknown index="552" dependencies="" dependenciesKind=""/>
      <Unknown index="604" dependencies="" dependenciesKind=""/>
      <Unknown index="605" dependencies="" dependenciesKind=""/>
      <Unknown index="620" dependencies="" dependenciesKind=""/>
      <Unknown index="621" dependencies="" dependenciesKind=""/>
      <Unknown index="636" dependencies="" dependenciesKind=""/>
      <Unknown index="637" dependencies="" dependenciesKind=""/>
      <Unknown index="652" dependencies="" dependenciesKind=""/>
      <Unknown index="653" dependencies="" dependenciesKind=""/>
      <Unknown index="668" dependencies="" dependenciesKind=""/>
      <Unknown index="669" dependencies="" dependenciesKind=""/>
      <Unknown index="684" dependencies="" dependenciesKind=""/>
      <Unknown index="685" dependencies="" dependenciesKind=""/>
      <Unknown index="700" dependencies="" dependenciesKind=""/>
      <Unknown index="701" dependencies="" dependenciesKind=""/>
      <Unknown index="716" dependencies="" dependenciesKind=""/>
      <Unknown index="717" dependencies="" dependenciesKind=""/>
      <Unknown index="740" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="741" dependencies="1 5 9" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="742" dependencies="9" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AutomaticD4" guid="{1231a155-b229-71c2-7064-243f0ac0bff1}" description="Eight-speed automatic transmission in D4 ([Su et al. 2019]): sets P1-P3, helical pairs G58, G47, G61, G2-11, clutches C2, C3, C4 closed" generationTool="geartrain 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AutomaticD4" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="1e-6" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="engine.speed" valueReference="0" description="prescribed speed at port engine" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5" start="209.43951023931953"/>
    </ScalarVariable>
    <ScalarVariable name="engine.torque" valueReference="1" description="torque the port shaft applies to the train at engine, positive in the forward sense of its member, the way it turns when the reference speed is positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="engine.angle" valueReference="2" description="angle of port node engine" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="engine.power" valueReference="3" description="mean power the port engine put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.torque" valueReference="4" description="torque applied at port wheels, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1e10" max="1e10" start="-804.6"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.speed" valueReference="5" description="speed of port node wheels" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.angle" valueReference="6" description="angle of port node wheels" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.power" valueReference="7" description="mean power the port wheels put into the train over the last communication step (negative: taken out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G47.dte" valueReference="8" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.force" valueReference="9" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.stiffness" valueReference="10" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G47.ste" valueReference="11" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.dte_rms" valueReference="12" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.dte_pp" valueReference="13" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.contact" valueReference="14" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G47.force_max" valueReference="15" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.power_loss" valueReference="16" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G47.friction_force" valueReference="17" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.friction_coefficient_used" valueReference="18" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.dte" valueReference="19" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.force" valueReference="20" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.stiffness" valueReference="21" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G58.ste" valueReference="22" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.dte_rms" valueReference="23" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.dte_pp" valueReference="24" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.contact" valueReference="25" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G58.force_max" valueReference="26" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.power_loss" valueReference="27" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G58.friction_force" valueReference="28" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.friction_coefficient_used" valueReference="29" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.dte" valueReference="30" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.force" valueReference="31" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.stiffness" valueReference="32" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G61.ste" valueReference="33" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.dte_rms" valueReference="34" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.dte_pp" valueReference="35" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.contact" valueReference="36" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G61.force_max" valueReference="37" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.power_loss" valueReference="38" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G61.friction_force" valueReference="39" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.friction_coefficient_used" valueReference="40" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.dte" valueReference="41" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.force" valueReference="42" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.stiffness" valueReference="43" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G211.ste" valueReference="44" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.dte_rms" valueReference="45" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.dte_pp" valueReference="46" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.contact" valueReference="47" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G211.force_max" valueReference="48" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.power_loss" valueReference="49" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G211.friction_force" valueReference="50" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.friction_coefficient_used" valueReference="51" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].dte" valueReference="52" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].force" valueReference="53" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].stiffness" valueReference="54" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].ste" valueReference="55" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].dte_rms" valueReference="56" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].dte_pp" valueReference="57" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].contact" valueReference="58" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].force_max" valueReference="59" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].power_loss" valueReference="60" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].friction_force" valueReference="61" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].friction_coefficient_used" valueReference="62" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].dte" valueReference="63" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].force" valueReference="64" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].stiffness" valueReference="65" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].ste" valueReference="66" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].dte_rms" valueReference="67" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].dte_pp" valueReference="68" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].contact" valueReference="69" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].force_max" valueReference="70" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].power_loss" valueReference="71" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].friction_force" valueReference="72" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].friction_coefficient_used" valueReference="73" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].dte" valueReference="74" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].force" valueReference="75" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].stiffness" valueReference="76" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].ste" valueReference="77" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].dte_rms" valueReference="78" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].dte_pp" valueReference="79" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].contact" valueReference="80" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].force_max" valueReference="81" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].power_loss" valueReference="82" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].friction_force" valueReference="83" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].friction_coefficient_used" valueReference="84" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].dte" valueReference="85" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].force" valueReference="86" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].stiffness" valueReference="87" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].ste" valueReference="88" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].dte_rms" valueReference="89" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].dte_pp" valueReference="90" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].contact" valueReference="91" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].force_max" valueReference="92" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].power_loss" valueReference="93" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].friction_force" valueReference="94" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].friction_coefficient_used" valueReference="95" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].dte" valueReference="96" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].force" valueReference="97" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].stiffness" valueReference="98" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].ste" valueReference="99" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].dte_rms" valueReference="100" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].dte_pp" valueReference="101" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].contact" valueReference="102" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].force_max" valueReference="103" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].power_loss" valueReference="104" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].friction_force" valueReference="105" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].friction_coefficient_used" valueReference="106" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].dte" valueReference="107" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].force" valueReference="108" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].stiffness" valueReference="109" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].ste" valueReference="110" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].dte_rms" valueReference="111" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].dte_pp" valueReference="112" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].contact" valueReference="113" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].force_max" valueReference="114" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].power_loss" valueReference="115" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].friction_force" valueReference="116" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].friction_coefficient_used" valueReference="117" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].dte" valueReference="118" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].force" valueReference="119" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].stiffness" valueReference="120" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].ste" valueReference="121" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].dte_rms" valueReference="122" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].dte_pp" valueReference="123" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].contact" valueReference="124" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].force_max" valueReference="125" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].power_loss" valueReference="126" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].friction_force" valueReference="127" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].friction_coefficient_used" valueReference="128" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].dte" valueReference="129" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].force" valueReference="130" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].stiffness" valueReference="131" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].ste" valueReference="132" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].dte_rms" valueReference="133" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].dte_pp" valueReference="134" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].contact" valueReference="135" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].force_max" valueReference="136" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].power_loss" valueReference="137" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].friction_force" valueReference="138" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].friction_coefficient_used" valueReference="139" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].dte" valueReference="140" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].force" valueReference="141" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].stiffness" valueReference="142" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].ste" valueReference="143" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].dte_rms" valueReference="144" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].dte_pp" valueReference="145" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].contact" valueReference="146" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].force_max" valueReference="147" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].power_loss" valueReference="148" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].friction_force" valueReference="149" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].friction_coefficient_used" valueReference="150" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].dte" valueReference="151" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].force" valueReference="152" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].stiffness" valueReference="153" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].ste" valueReference="154" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].dte_rms" valueReference="155" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].dte_pp" valueReference="156" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].contact" valueReference="157" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].force_max" valueReference="158" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].power_loss" valueReference="159" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].friction_force" valueReference="160" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].friction_coefficient_used" valueReference="161" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].dte" valueReference="162" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].force" valueReference="163" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].stiffness" valueReference="164" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].ste" valueReference="165" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].dte_rms" valueReference="166" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].dte_pp" valueReference="167" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].contact" valueReference="168" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].force_max" valueReference="169" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].power_loss" valueReference="170" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].friction_force" valueReference="171" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].friction_coefficient_used" valueReference="172" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].dte" valueReference="173" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].force" valueReference="174" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].stiffness" valueReference="175" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].ste" valueReference="176" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].dte_rms" valueReference="177" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].dte_pp" valueReference="178" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].contact" valueReference="179" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].force_max" valueReference="180" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].power_loss" valueReference="181" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].friction_force" valueReference="182" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].friction_coefficient_used" valueReference="183" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].dte" valueReference="184" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].force" valueReference="185" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].stiffness" valueReference="186" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].ste" valueReference="187" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].dte_rms" valueReference="188" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].dte_pp" valueReference="189" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].contact" valueReference="190" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].force_max" valueReference="191" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].power_loss" valueReference="192" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].friction_force" valueReference="193" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].friction_coefficient_used" valueReference="194" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].dte" valueReference="195" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].force" valueReference="196" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].stiffness" valueReference="197" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].ste" valueReference="198" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].dte_rms" valueReference="199" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].dte_pp" valueReference="200" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].contact" valueReference="201" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].force_max" valueReference="202" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].power_loss" valueReference="203" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].friction_force" valueReference="204" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].friction_coefficient_used" valueReference="205" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].dte" valueReference="206" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].force" valueReference="207" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].stiffness" valueReference="208" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].ste" valueReference="209" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].dte_rms" valueReference="210" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].dte_pp" valueReference="211" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].contact" valueReference="212" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].force_max" valueReference="213" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].power_loss" valueReference="214" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].friction_force" valueReference="215" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].friction_coefficient_used" valueReference="216" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].dte" valueReference="217" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].force" valueReference="218" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].stiffness" valueReference="219" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].ste" valueReference="220" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].dte_rms" valueReference="221" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].dte_pp" valueReference="222" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].contact" valueReference="223" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].force_max" valueReference="224" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].power_loss" valueReference="225" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].friction_force" valueReference="226" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].friction_coefficient_used" valueReference="227" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].dte" valueReference="228" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].force" valueReference="229" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].stiffness" valueReference="230" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].ste" valueReference="231" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].dte_rms" valueReference="232" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].dte_pp" valueReference="233" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].contact" valueReference="234" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].force_max" valueReference="235" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].power_loss" valueReference="236" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].friction_force" valueReference="237" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].friction_coefficient_used" valueReference="238" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].dte" valueReference="239" description="dynamic transmission error along the tooth normal, v^T q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].force" valueReference="240" description="dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].stiffness" valueReference="241" description="mesh stiffness k(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m" min="-1e14" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].ste" valueReference="242" description="static transmission error e(phi) now" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].dte_rms" valueReference="243" description="RMS of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].dte_pp" valueReference="244" description="peak-to-peak of dte over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].contact" valueReference="245" description="flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks" causality="output" variability="discrete" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].force_max" valueReference="246" description="largest tooth force over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].power_loss" valueReference="247" description="mean power lost in the mesh over the last communication step: the teeth&apos;s sliding friction and the mesh damping" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].friction_force" valueReference="248" description="sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].friction_coefficient_used" valueReference="249" description="friction coefficient of the teeth in this communication step (ISO/TR 14179-2&apos;s follows the last step&apos;s load and the speed)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.fx" valueReference="250" description="force bearing G5_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.fy" valueReference="251" description="force bearing G5_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.fz" valueReference="252" description="force bearing G5_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.power_loss" valueReference="253" description="mean power lost in bearing G5_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.fx" valueReference="254" description="force bearing G6_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.fy" valueReference="255" description="force bearing G6_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.fz" valueReference="256" description="force bearing G6_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.power_loss" valueReference="257" description="mean power lost in bearing G6_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.fx" valueReference="258" description="force bearing G1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.fy" valueReference="259" description="force bearing G1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.fz" valueReference="260" description="force bearing G1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.power_loss" valueReference="261" description="mean power lost in bearing G1_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.fx" valueReference="262" description="force bearing G2_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.fy" valueReference="263" description="force bearing G2_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.fz" valueReference="264" description="force bearing G2_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.power_loss" valueReference="265" description="mean power lost in bearing G2_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.fx" valueReference="266" description="force bearing G11_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.fy" valueReference="267" description="force bearing G11_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.fz" valueReference="268" description="force bearing G11_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.power_loss" valueReference="269" description="mean power lost in bearing G11_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.fx" valueReference="270" description="force bearing R1_G4_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.fy" valueReference="271" description="force bearing R1_G4_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.fz" valueReference="272" description="force bearing R1_G4_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.power_loss" valueReference="273" description="mean power lost in bearing R1_G4_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.fx" valueReference="274" description="force bearing S2_G7_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.fy" valueReference="275" description="force bearing S2_G7_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.fz" valueReference="276" description="force bearing S2_G7_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.power_loss" valueReference="277" description="mean power lost in bearing S2_G7_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.fx" valueReference="278" description="force bearing R2_G8_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.fy" valueReference="279" description="force bearing R2_G8_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.fz" valueReference="280" description="force bearing R2_G8_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.power_loss" valueReference="281" description="mean power lost in bearing R2_G8_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.fx" valueReference="282" description="force bearing S1_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.fy" valueReference="283" description="force bearing S1_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.fz" valueReference="284" description="force bearing S1_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.power_loss" valueReference="285" description="mean power lost in bearing S1_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.fx" valueReference="286" description="force bearing S3_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.fy" valueReference="287" description="force bearing S3_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.fz" valueReference="288" description="force bearing S3_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.power_loss" valueReference="289" description="mean power lost in bearing S3_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.fx" valueReference="290" description="force bearing R3_bearing transmits to the housing along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.fy" valueReference="291" description="force bearing R3_bearing transmits to the housing along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.fz" valueReference="292" description="force bearing R3_bearing transmits to the housing along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.power_loss" valueReference="293" description="mean power lost in bearing R3_bearing over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="G4.x" valueReference="294" description="translation of the body of gear G4 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G4.y" valueReference="295" description="translation of the body of gear G4 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G4.z" valueReference="296" description="translation of the body of gear G4 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G4.speed" valueReference="297" description="speed of gear G4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G7.x" valueReference="298" description="translation of the body of gear G7 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.y" valueReference="299" description="translation of the body of gear G7 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.z" valueReference="300" description="translation of the body of gear G7 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.speed" valueReference="301" description="speed of gear G7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G5.x" valueReference="302" description="translation of the centre of mass of the body of gear G5 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.y" valueReference="303" description="translation of the centre of mass of the body of gear G5 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.z" valueReference="304" description="translation of the centre of mass of the body of gear G5 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.speed" valueReference="305" description="speed of gear G5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G8.x" valueReference="306" description="translation of the body of gear G8 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.y" valueReference="307" description="translation of the body of gear G8 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.z" valueReference="308" description="translation of the body of gear G8 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.speed" valueReference="309" description="speed of gear G8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G6.x" valueReference="310" description="translation of the centre of mass of the body of gear G6 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.y" valueReference="311" description="translation of the centre of mass of the body of gear G6 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.z" valueReference="312" description="translation of the centre of mass of the body of gear G6 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.speed" valueReference="313" description="speed of gear G6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G1.x" valueReference="314" description="translation of the centre of mass of the body of gear G1 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.y" valueReference="315" description="translation of the centre of mass of the body of gear G1 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.z" valueReference="316" description="translation of the centre of mass of the body of gear G1 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.speed" valueReference="317" description="speed of gear G1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G2.x" valueReference="318" description="translation of the centre of mass of the body of gear G2 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.y" valueReference="319" description="translation of the centre of mass of the body of gear G2 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.z" valueReference="320" description="translation of the centre of mass of the body of gear G2 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.speed" valueReference="321" description="speed of gear G2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="G11.x" valueReference="322" description="translation of the centre of mass of the body of gear G11 along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.y" valueReference="323" description="translation of the centre of mass of the body of gear G11 along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.z" valueReference="324" description="translation of the centre of mass of the body of gear G11 along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.speed" valueReference="325" description="speed of gear G11" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="S1.x" valueReference="326" description="translation of the body of gear S1 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.y" valueReference="327" description="translation of the body of gear S1 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.z" valueReference="328" description="translation of the body of gear S1 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.speed" valueReference="329" description="speed of gear S1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="R1.x" valueReference="330" description="translation of the body of gear R1 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.y" valueReference="331" description="translation of the body of gear R1 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.z" valueReference="332" description="translation of the body of gear R1 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.speed" valueReference="333" description="speed of gear R1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="S2.x" valueReference="334" description="translation of the body of gear S2 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.y" valueReference="335" description="translation of the body of gear S2 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.z" valueReference="336" description="translation of the body of gear S2 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.speed" valueReference="337" description="speed of gear S2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="R2.x" valueReference="338" description="translation of the body of gear R2 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.y" valueReference="339" description="translation of the body of gear R2 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.z" valueReference="340" description="translation of the body of gear R2 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.speed" valueReference="341" description="speed of gear R2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="S3.x" valueReference="342" description="translation of the body of gear S3 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.y" valueReference="343" description="translation of the body of gear S3 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.z" valueReference="344" description="translation of the body of gear S3 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.speed" valueReference="345" description="speed of gear S3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="R3.x" valueReference="346" description="translation of the body of gear R3 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.y" valueReference="347" description="translation of the body of gear R3 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.z" valueReference="348" description="translation of the body of gear R3 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.speed" valueReference="349" description="speed of gear R3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].x" valueReference="350" description="translation of the centre of mass of the body of gear P1.planet[1] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].y" valueReference="351" description="translation of the centre of mass of the body of gear P1.planet[1] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].z" valueReference="352" description="translation of the centre of mass of the body of gear P1.planet[1] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].speed" valueReference="353" description="speed of gear P1.planet[1], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H1 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].x" valueReference="354" description="translation of the centre of mass of the body of gear P1.planet[2] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].y" valueReference="355" description="translation of the centre of mass of the body of gear P1.planet[2] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].z" valueReference="356" description="translation of the centre of mass of the body of gear P1.planet[2] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].speed" valueReference="357" description="speed of gear P1.planet[2], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H1 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].x" valueReference="358" description="translation of the centre of mass of the body of gear P1.planet[3] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].y" valueReference="359" description="translation of the centre of mass of the body of gear P1.planet[3] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].z" valueReference="360" description="translation of the centre of mass of the body of gear P1.planet[3] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].speed" valueReference="361" description="speed of gear P1.planet[3], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H1 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].x" valueReference="362" description="translation of the centre of mass of the body of gear P2.planet[1] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].y" valueReference="363" description="translation of the centre of mass of the body of gear P2.planet[1] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].z" valueReference="364" description="translation of the centre of mass of the body of gear P2.planet[1] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].speed" valueReference="365" description="speed of gear P2.planet[1], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H2 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].x" valueReference="366" description="translation of the centre of mass of the body of gear P2.planet[2] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].y" valueReference="367" description="translation of the centre of mass of the body of gear P2.planet[2] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].z" valueReference="368" description="translation of the centre of mass of the body of gear P2.planet[2] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].speed" valueReference="369" description="speed of gear P2.planet[2], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H2 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].x" valueReference="370" description="translation of the centre of mass of the body of gear P2.planet[3] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].y" valueReference="371" description="translation of the centre of mass of the body of gear P2.planet[3] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].z" valueReference="372" description="translation of the centre of mass of the body of gear P2.planet[3] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].speed" valueReference="373" description="speed of gear P2.planet[3], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H2 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].x" valueReference="374" description="translation of the centre of mass of the body of gear P3.planet[1] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].y" valueReference="375" description="translation of the centre of mass of the body of gear P3.planet[1] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].z" valueReference="376" description="translation of the centre of mass of the body of gear P3.planet[1] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].speed" valueReference="377" description="speed of gear P3.planet[1], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H3 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].x" valueReference="378" description="translation of the centre of mass of the body of gear P3.planet[2] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].y" valueReference="379" description="translation of the centre of mass of the body of gear P3.planet[2] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].z" valueReference="380" description="translation of the centre of mass of the body of gear P3.planet[2] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].speed" valueReference="381" description="speed of gear P3.planet[2], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H3 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].x" valueReference="382" description="translation of the centre of mass of the body of gear P3.planet[3] along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].y" valueReference="383" description="translation of the centre of mass of the body of gear P3.planet[3] along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].z" valueReference="384" description="translation of the centre of mass of the body of gear P3.planet[3] along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].speed" valueReference="385" description="speed of gear P3.planet[3], absolute: against the housing, in the planet&apos;s own forward sense (its spin against H3 is the difference of the two absolute speeds taken in one direction)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="H1.x" valueReference="386" description="translation of the body of carrier H1 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H1.y" valueReference="387" description="translation of the body of carrier H1 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H1.z" valueReference="388" description="translation of the body of carrier H1 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H1.speed" valueReference="389" description="speed of carrier H1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="H2.x" valueReference="390" description="translation of the body of carrier H2 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H2.y" valueReference="391" description="translation of the body of carrier H2 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H2.z" valueReference="392" description="translation of the body of carrier H2 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H2.speed" valueReference="393" description="speed of carrier H2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="H3.x" valueReference="394" description="translation of the body of carrier H3 along x in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H3.y" valueReference="395" description="translation of the body of carrier H3 along y in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H3.z" valueReference="396" description="translation of the body of carrier H3 along z in the carrier frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="H3.speed" valueReference="397" description="speed of carrier H3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" min="-1e5" max="1e5"/>
    </ScalarVariable>
    <ScalarVariable name="C2.torque" valueReference="398" description="torque clutch C2 transmits from R2 to H3 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="C3.torque" valueReference="399" description="torque clutch C3 transmits from G4 to G5 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="C4.torque" valueReference="400" description="torque clutch C4 transmits from S1 to G6 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="C1.torque" valueReference="401" description="torque clutch C1 transmits from G5 to H1 (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="B1.torque" valueReference="402" description="torque brake B1 takes from S1 to the housing (0 while open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planets.load_sharing" valueReference="403" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planets.load_sharing_period" valueReference="404" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planets.load_sharing" valueReference="405" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planets.load_sharing_period" valueReference="406" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planets.load_sharing" valueReference="407" description="load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planets.load_sharing_period" valueReference="408" description="N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G5.rx" valueReference="409" description="tilt of the body of gear G5 about x (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G5.ry" valueReference="410" description="tilt of the body of gear G5 about y (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G6.rx" valueReference="411" description="tilt of the body of gear G6 about x (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G6.ry" valueReference="412" description="tilt of the body of gear G6 about y (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G1.rx" valueReference="413" description="tilt of the body of gear G1 about x (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G1.ry" valueReference="414" description="tilt of the body of gear G1 about y (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G2.rx" valueReference="415" description="tilt of the body of gear G2 about x (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G2.ry" valueReference="416" description="tilt of the body of gear G2 about y (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G11.rx" valueReference="417" description="tilt of the body of gear G11 about x (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G11.ry" valueReference="418" description="tilt of the body of gear G11 about y (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].rx" valueReference="419" description="tilt of the body of gear P1.planet[1] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].ry" valueReference="420" description="tilt of the body of gear P1.planet[1] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].rx" valueReference="421" description="tilt of the body of gear P1.planet[2] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].ry" valueReference="422" description="tilt of the body of gear P1.planet[2] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].rx" valueReference="423" description="tilt of the body of gear P1.planet[3] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].ry" valueReference="424" description="tilt of the body of gear P1.planet[3] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].rx" valueReference="425" description="tilt of the body of gear P2.planet[1] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].ry" valueReference="426" description="tilt of the body of gear P2.planet[1] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].rx" valueReference="427" description="tilt of the body of gear P2.planet[2] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].ry" valueReference="428" description="tilt of the body of gear P2.planet[2] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].rx" valueReference="429" description="tilt of the body of gear P2.planet[3] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].ry" valueReference="430" description="tilt of the body of gear P2.planet[3] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].rx" valueReference="431" description="tilt of the body of gear P3.planet[1] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].ry" valueReference="432" description="tilt of the body of gear P3.planet[1] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].rx" valueReference="433" description="tilt of the body of gear P3.planet[2] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].ry" valueReference="434" description="tilt of the body of gear P3.planet[2] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].rx" valueReference="435" description="tilt of the body of gear P3.planet[3] about x in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].ry" valueReference="436" description="tilt of the body of gear P3.planet[3] about y in the carrier frame (right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.mx" valueReference="437" description="moment bearing G5_bearing transmits to the housing about x (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.my" valueReference="438" description="moment bearing G5_bearing transmits to the housing about y (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.mx" valueReference="439" description="moment bearing G6_bearing transmits to the housing about x (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.my" valueReference="440" description="moment bearing G6_bearing transmits to the housing about y (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.mx" valueReference="441" description="moment bearing G1_bearing transmits to the housing about x (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.my" valueReference="442" description="moment bearing G1_bearing transmits to the housing about y (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.mx" valueReference="443" description="moment bearing G2_bearing transmits to the housing about x (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.my" valueReference="444" description="moment bearing G2_bearing transmits to the housing about y (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.mx" valueReference="445" description="moment bearing G11_bearing transmits to the housing about x (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.my" valueReference="446" description="moment bearing G11_bearing transmits to the housing about y (its k_tilt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="train.power_loss" valueReference="447" description="mean power the whole train lost over the last communication step: teeth friction, bearing losses and every damper" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="train.efficiency" valueReference="448" description="1 - loss / (power the ports put in), means over the last communication step, whichever way the power flows: never above 1; the ports&apos; power out over in over whole mesh cycles of steady running; 0 while no power flows in or the stored energy pays the losses" causality="output" variability="continuous" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="train.heat" valueReference="449" description="heat the train&apos;s losses made since the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="J" displayUnit="kJ" min="-1e12" max="1e12"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].frequency" valueReference="450" description="natural frequency 1 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].torsional" valueReference="451" description="fraction of the kinetic energy of mode 1 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].lateral" valueReference="452" description="fraction of the kinetic energy of mode 1 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].axial" valueReference="453" description="fraction of the kinetic energy of mode 1 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].tilt" valueReference="454" description="fraction of the kinetic energy of mode 1 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].mesh_strain" valueReference="455" description="fraction of the strain energy of mode 1 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].bearing_strain" valueReference="456" description="fraction of the strain energy of mode 1 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[1].part" valueReference="457" description="part with the largest share of the kinetic energy of mode 1: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].frequency" valueReference="458" description="natural frequency 2 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].torsional" valueReference="459" description="fraction of the kinetic energy of mode 2 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].lateral" valueReference="460" description="fraction of the kinetic energy of mode 2 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].axial" valueReference="461" description="fraction of the kinetic energy of mode 2 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].tilt" valueReference="462" description="fraction of the kinetic energy of mode 2 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].mesh_strain" valueReference="463" description="fraction of the strain energy of mode 2 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].bearing_strain" valueReference="464" description="fraction of the strain energy of mode 2 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[2].part" valueReference="465" description="part with the largest share of the kinetic energy of mode 2: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].frequency" valueReference="466" description="natural frequency 3 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].torsional" valueReference="467" description="fraction of the kinetic energy of mode 3 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].lateral" valueReference="468" description="fraction of the kinetic energy of mode 3 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].axial" valueReference="469" description="fraction of the kinetic energy of mode 3 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].tilt" valueReference="470" description="fraction of the kinetic energy of mode 3 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].mesh_strain" valueReference="471" description="fraction of the strain energy of mode 3 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].bearing_strain" valueReference="472" description="fraction of the strain energy of mode 3 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[3].part" valueReference="473" description="part with the largest share of the kinetic energy of mode 3: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].frequency" valueReference="474" description="natural frequency 4 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].torsional" valueReference="475" description="fraction of the kinetic energy of mode 4 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].lateral" valueReference="476" description="fraction of the kinetic energy of mode 4 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].axial" valueReference="477" description="fraction of the kinetic energy of mode 4 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].tilt" valueReference="478" description="fraction of the kinetic energy of mode 4 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].mesh_strain" valueReference="479" description="fraction of the strain energy of mode 4 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].bearing_strain" valueReference="480" description="fraction of the strain energy of mode 4 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[4].part" valueReference="481" description="part with the largest share of the kinetic energy of mode 4: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].frequency" valueReference="482" description="natural frequency 5 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].torsional" valueReference="483" description="fraction of the kinetic energy of mode 5 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].lateral" valueReference="484" description="fraction of the kinetic energy of mode 5 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].axial" valueReference="485" description="fraction of the kinetic energy of mode 5 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].tilt" valueReference="486" description="fraction of the kinetic energy of mode 5 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].mesh_strain" valueReference="487" description="fraction of the strain energy of mode 5 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].bearing_strain" valueReference="488" description="fraction of the strain energy of mode 5 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[5].part" valueReference="489" description="part with the largest share of the kinetic energy of mode 5: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].frequency" valueReference="490" description="natural frequency 6 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].torsional" valueReference="491" description="fraction of the kinetic energy of mode 6 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].lateral" valueReference="492" description="fraction of the kinetic energy of mode 6 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].axial" valueReference="493" description="fraction of the kinetic energy of mode 6 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].tilt" valueReference="494" description="fraction of the kinetic energy of mode 6 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].mesh_strain" valueReference="495" description="fraction of the strain energy of mode 6 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].bearing_strain" valueReference="496" description="fraction of the strain energy of mode 6 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[6].part" valueReference="497" description="part with the largest share of the kinetic energy of mode 6: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].frequency" valueReference="498" description="natural frequency 7 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].torsional" valueReference="499" description="fraction of the kinetic energy of mode 7 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].lateral" valueReference="500" description="fraction of the kinetic energy of mode 7 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].axial" valueReference="501" description="fraction of the kinetic energy of mode 7 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].tilt" valueReference="502" description="fraction of the kinetic energy of mode 7 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].mesh_strain" valueReference="503" description="fraction of the strain energy of mode 7 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].bearing_strain" valueReference="504" description="fraction of the strain energy of mode 7 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[7].part" valueReference="505" description="part with the largest share of the kinetic energy of mode 7: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].frequency" valueReference="506" description="natural frequency 8 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].torsional" valueReference="507" description="fraction of the kinetic energy of mode 8 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].lateral" valueReference="508" description="fraction of the kinetic energy of mode 8 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].axial" valueReference="509" description="fraction of the kinetic energy of mode 8 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].tilt" valueReference="510" description="fraction of the kinetic energy of mode 8 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].mesh_strain" valueReference="511" description="fraction of the strain energy of mode 8 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].bearing_strain" valueReference="512" description="fraction of the strain energy of mode 8 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[8].part" valueReference="513" description="part with the largest share of the kinetic energy of mode 8: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].frequency" valueReference="514" description="natural frequency 9 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].torsional" valueReference="515" description="fraction of the kinetic energy of mode 9 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].lateral" valueReference="516" description="fraction of the kinetic energy of mode 9 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].axial" valueReference="517" description="fraction of the kinetic energy of mode 9 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].tilt" valueReference="518" description="fraction of the kinetic energy of mode 9 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].mesh_strain" valueReference="519" description="fraction of the strain energy of mode 9 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].bearing_strain" valueReference="520" description="fraction of the strain energy of mode 9 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[9].part" valueReference="521" description="part with the largest share of the kinetic energy of mode 9: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].frequency" valueReference="522" description="natural frequency 10 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].torsional" valueReference="523" description="fraction of the kinetic energy of mode 10 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].lateral" valueReference="524" description="fraction of the kinetic energy of mode 10 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].axial" valueReference="525" description="fraction of the kinetic energy of mode 10 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].tilt" valueReference="526" description="fraction of the kinetic energy of mode 10 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].mesh_strain" valueReference="527" description="fraction of the strain energy of mode 10 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].bearing_strain" valueReference="528" description="fraction of the strain energy of mode 10 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[10].part" valueReference="529" description="part with the largest share of the kinetic energy of mode 10: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].frequency" valueReference="530" description="natural frequency 11 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].torsional" valueReference="531" description="fraction of the kinetic energy of mode 11 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].lateral" valueReference="532" description="fraction of the kinetic energy of mode 11 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].axial" valueReference="533" description="fraction of the kinetic energy of mode 11 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].tilt" valueReference="534" description="fraction of the kinetic energy of mode 11 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].mesh_strain" valueReference="535" description="fraction of the strain energy of mode 11 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].bearing_strain" valueReference="536" description="fraction of the strain energy of mode 11 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[11].part" valueReference="537" description="part with the largest share of the kinetic energy of mode 11: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].frequency" valueReference="538" description="natural frequency 12 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].torsional" valueReference="539" description="fraction of the kinetic energy of mode 12 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].lateral" valueReference="540" description="fraction of the kinetic energy of mode 12 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].axial" valueReference="541" description="fraction of the kinetic energy of mode 12 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].tilt" valueReference="542" description="fraction of the kinetic energy of mode 12 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].mesh_strain" valueReference="543" description="fraction of the strain energy of mode 12 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].bearing_strain" valueReference="544" description="fraction of the strain energy of mode 12 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[12].part" valueReference="545" description="part with the largest share of the kinetic energy of mode 12: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].frequency" valueReference="546" description="natural frequency 13 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].torsional" valueReference="547" description="fraction of the kinetic energy of mode 13 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].lateral" valueReference="548" description="fraction of the kinetic energy of mode 13 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].axial" valueReference="549" description="fraction of the kinetic energy of mode 13 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].tilt" valueReference="550" description="fraction of the kinetic energy of mode 13 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].mesh_strain" valueReference="551" description="fraction of the strain energy of mode 13 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].bearing_strain" valueReference="552" description="fraction of the strain energy of mode 13 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[13].part" valueReference="553" description="part with the largest share of the kinetic energy of mode 13: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].frequency" valueReference="554" description="natural frequency 14 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].torsional" valueReference="555" description="fraction of the kinetic energy of mode 14 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].lateral" valueReference="556" description="fraction of the kinetic energy of mode 14 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].axial" valueReference="557" description="fraction of the kinetic energy of mode 14 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].tilt" valueReference="558" description="fraction of the kinetic energy of mode 14 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].mesh_strain" valueReference="559" description="fraction of the strain energy of mode 14 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].bearing_strain" valueReference="560" description="fraction of the strain energy of mode 14 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[14].part" valueReference="561" description="part with the largest share of the kinetic energy of mode 14: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].frequency" valueReference="562" description="natural frequency 15 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].torsional" valueReference="563" description="fraction of the kinetic energy of mode 15 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].lateral" valueReference="564" description="fraction of the kinetic energy of mode 15 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].axial" valueReference="565" description="fraction of the kinetic energy of mode 15 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].tilt" valueReference="566" description="fraction of the kinetic energy of mode 15 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].mesh_strain" valueReference="567" description="fraction of the strain energy of mode 15 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].bearing_strain" valueReference="568" description="fraction of the strain energy of mode 15 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[15].part" valueReference="569" description="part with the largest share of the kinetic energy of mode 15: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].frequency" valueReference="570" description="natural frequency 16 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].torsional" valueReference="571" description="fraction of the kinetic energy of mode 16 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].lateral" valueReference="572" description="fraction of the kinetic energy of mode 16 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].axial" valueReference="573" description="fraction of the kinetic energy of mode 16 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].tilt" valueReference="574" description="fraction of the kinetic energy of mode 16 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].mesh_strain" valueReference="575" description="fraction of the strain energy of mode 16 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].bearing_strain" valueReference="576" description="fraction of the strain energy of mode 16 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[16].part" valueReference="577" description="part with the largest share of the kinetic energy of mode 16: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].frequency" valueReference="578" description="natural frequency 17 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].torsional" valueReference="579" description="fraction of the kinetic energy of mode 17 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].lateral" valueReference="580" description="fraction of the kinetic energy of mode 17 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].axial" valueReference="581" description="fraction of the kinetic energy of mode 17 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].tilt" valueReference="582" description="fraction of the kinetic energy of mode 17 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].mesh_strain" valueReference="583" description="fraction of the strain energy of mode 17 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].bearing_strain" valueReference="584" description="fraction of the strain energy of mode 17 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[17].part" valueReference="585" description="part with the largest share of the kinetic energy of mode 17: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].frequency" valueReference="586" description="natural frequency 18 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].torsional" valueReference="587" description="fraction of the kinetic energy of mode 18 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].lateral" valueReference="588" description="fraction of the kinetic energy of mode 18 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].axial" valueReference="589" description="fraction of the kinetic energy of mode 18 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].tilt" valueReference="590" description="fraction of the kinetic energy of mode 18 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].mesh_strain" valueReference="591" description="fraction of the strain energy of mode 18 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].bearing_strain" valueReference="592" description="fraction of the strain energy of mode 18 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[18].part" valueReference="593" description="part with the largest share of the kinetic energy of mode 18: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].frequency" valueReference="594" description="natural frequency 19 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].torsional" valueReference="595" description="fraction of the kinetic energy of mode 19 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].lateral" valueReference="596" description="fraction of the kinetic energy of mode 19 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].axial" valueReference="597" description="fraction of the kinetic energy of mode 19 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].tilt" valueReference="598" description="fraction of the kinetic energy of mode 19 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].mesh_strain" valueReference="599" description="fraction of the strain energy of mode 19 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].bearing_strain" valueReference="600" description="fraction of the strain energy of mode 19 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[19].part" valueReference="601" description="part with the largest share of the kinetic energy of mode 19: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].frequency" valueReference="602" description="natural frequency 20 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].torsional" valueReference="603" description="fraction of the kinetic energy of mode 20 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].lateral" valueReference="604" description="fraction of the kinetic energy of mode 20 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].axial" valueReference="605" description="fraction of the kinetic energy of mode 20 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].tilt" valueReference="606" description="fraction of the kinetic energy of mode 20 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].mesh_strain" valueReference="607" description="fraction of the strain energy of mode 20 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].bearing_strain" valueReference="608" description="fraction of the strain energy of mode 20 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[20].part" valueReference="609" description="part with the largest share of the kinetic energy of mode 20: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].frequency" valueReference="610" description="natural frequency 21 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].torsional" valueReference="611" description="fraction of the kinetic energy of mode 21 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].lateral" valueReference="612" description="fraction of the kinetic energy of mode 21 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].axial" valueReference="613" description="fraction of the kinetic energy of mode 21 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].tilt" valueReference="614" description="fraction of the kinetic energy of mode 21 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].mesh_strain" valueReference="615" description="fraction of the strain energy of mode 21 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].bearing_strain" valueReference="616" description="fraction of the strain energy of mode 21 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[21].part" valueReference="617" description="part with the largest share of the kinetic energy of mode 21: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].frequency" valueReference="618" description="natural frequency 22 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].torsional" valueReference="619" description="fraction of the kinetic energy of mode 22 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].lateral" valueReference="620" description="fraction of the kinetic energy of mode 22 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].axial" valueReference="621" description="fraction of the kinetic energy of mode 22 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].tilt" valueReference="622" description="fraction of the kinetic energy of mode 22 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].mesh_strain" valueReference="623" description="fraction of the strain energy of mode 22 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].bearing_strain" valueReference="624" description="fraction of the strain energy of mode 22 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[22].part" valueReference="625" description="part with the largest share of the kinetic energy of mode 22: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].frequency" valueReference="626" description="natural frequency 23 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].torsional" valueReference="627" description="fraction of the kinetic energy of mode 23 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].lateral" valueReference="628" description="fraction of the kinetic energy of mode 23 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].axial" valueReference="629" description="fraction of the kinetic energy of mode 23 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].tilt" valueReference="630" description="fraction of the kinetic energy of mode 23 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].mesh_strain" valueReference="631" description="fraction of the strain energy of mode 23 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].bearing_strain" valueReference="632" description="fraction of the strain energy of mode 23 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[23].part" valueReference="633" description="part with the largest share of the kinetic energy of mode 23: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].frequency" valueReference="634" description="natural frequency 24 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].torsional" valueReference="635" description="fraction of the kinetic energy of mode 24 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].lateral" valueReference="636" description="fraction of the kinetic energy of mode 24 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].axial" valueReference="637" description="fraction of the kinetic energy of mode 24 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].tilt" valueReference="638" description="fraction of the kinetic energy of mode 24 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].mesh_strain" valueReference="639" description="fraction of the strain energy of mode 24 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].bearing_strain" valueReference="640" description="fraction of the strain energy of mode 24 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[24].part" valueReference="641" description="part with the largest share of the kinetic energy of mode 24: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].frequency" valueReference="642" description="natural frequency 25 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].torsional" valueReference="643" description="fraction of the kinetic energy of mode 25 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].lateral" valueReference="644" description="fraction of the kinetic energy of mode 25 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].axial" valueReference="645" description="fraction of the kinetic energy of mode 25 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].tilt" valueReference="646" description="fraction of the kinetic energy of mode 25 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].mesh_strain" valueReference="647" description="fraction of the strain energy of mode 25 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].bearing_strain" valueReference="648" description="fraction of the strain energy of mode 25 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[25].part" valueReference="649" description="part with the largest share of the kinetic energy of mode 25: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].frequency" valueReference="650" description="natural frequency 26 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].torsional" valueReference="651" description="fraction of the kinetic energy of mode 26 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].lateral" valueReference="652" description="fraction of the kinetic energy of mode 26 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].axial" valueReference="653" description="fraction of the kinetic energy of mode 26 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].tilt" valueReference="654" description="fraction of the kinetic energy of mode 26 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].mesh_strain" valueReference="655" description="fraction of the strain energy of mode 26 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].bearing_strain" valueReference="656" description="fraction of the strain energy of mode 26 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[26].part" valueReference="657" description="part with the largest share of the kinetic energy of mode 26: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].frequency" valueReference="658" description="natural frequency 27 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].torsional" valueReference="659" description="fraction of the kinetic energy of mode 27 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].lateral" valueReference="660" description="fraction of the kinetic energy of mode 27 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].axial" valueReference="661" description="fraction of the kinetic energy of mode 27 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].tilt" valueReference="662" description="fraction of the kinetic energy of mode 27 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].mesh_strain" valueReference="663" description="fraction of the strain energy of mode 27 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].bearing_strain" valueReference="664" description="fraction of the strain energy of mode 27 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[27].part" valueReference="665" description="part with the largest share of the kinetic energy of mode 27: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].frequency" valueReference="666" description="natural frequency 28 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].torsional" valueReference="667" description="fraction of the kinetic energy of mode 28 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].lateral" valueReference="668" description="fraction of the kinetic energy of mode 28 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].axial" valueReference="669" description="fraction of the kinetic energy of mode 28 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].tilt" valueReference="670" description="fraction of the kinetic energy of mode 28 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].mesh_strain" valueReference="671" description="fraction of the strain energy of mode 28 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].bearing_strain" valueReference="672" description="fraction of the strain energy of mode 28 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[28].part" valueReference="673" description="part with the largest share of the kinetic energy of mode 28: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].frequency" valueReference="674" description="natural frequency 29 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].torsional" valueReference="675" description="fraction of the kinetic energy of mode 29 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].lateral" valueReference="676" description="fraction of the kinetic energy of mode 29 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].axial" valueReference="677" description="fraction of the kinetic energy of mode 29 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].tilt" valueReference="678" description="fraction of the kinetic energy of mode 29 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].mesh_strain" valueReference="679" description="fraction of the strain energy of mode 29 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].bearing_strain" valueReference="680" description="fraction of the strain energy of mode 29 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[29].part" valueReference="681" description="part with the largest share of the kinetic energy of mode 29: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].frequency" valueReference="682" description="natural frequency 30 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].torsional" valueReference="683" description="fraction of the kinetic energy of mode 30 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].lateral" valueReference="684" description="fraction of the kinetic energy of mode 30 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].axial" valueReference="685" description="fraction of the kinetic energy of mode 30 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].tilt" valueReference="686" description="fraction of the kinetic energy of mode 30 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].mesh_strain" valueReference="687" description="fraction of the strain energy of mode 30 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].bearing_strain" valueReference="688" description="fraction of the strain energy of mode 30 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[30].part" valueReference="689" description="part with the largest share of the kinetic energy of mode 30: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].frequency" valueReference="690" description="natural frequency 31 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].torsional" valueReference="691" description="fraction of the kinetic energy of mode 31 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].lateral" valueReference="692" description="fraction of the kinetic energy of mode 31 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].axial" valueReference="693" description="fraction of the kinetic energy of mode 31 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].tilt" valueReference="694" description="fraction of the kinetic energy of mode 31 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].mesh_strain" valueReference="695" description="fraction of the strain energy of mode 31 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].bearing_strain" valueReference="696" description="fraction of the strain energy of mode 31 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[31].part" valueReference="697" description="part with the largest share of the kinetic energy of mode 31: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].frequency" valueReference="698" description="natural frequency 32 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].torsional" valueReference="699" description="fraction of the kinetic energy of mode 32 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].lateral" valueReference="700" description="fraction of the kinetic energy of mode 32 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].axial" valueReference="701" description="fraction of the kinetic energy of mode 32 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].tilt" valueReference="702" description="fraction of the kinetic energy of mode 32 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].mesh_strain" valueReference="703" description="fraction of the strain energy of mode 32 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].bearing_strain" valueReference="704" description="fraction of the strain energy of mode 32 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[32].part" valueReference="705" description="part with the largest share of the kinetic energy of mode 32: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].frequency" valueReference="706" description="natural frequency 33 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].torsional" valueReference="707" description="fraction of the kinetic energy of mode 33 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].lateral" valueReference="708" description="fraction of the kinetic energy of mode 33 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].axial" valueReference="709" description="fraction of the kinetic energy of mode 33 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].tilt" valueReference="710" description="fraction of the kinetic energy of mode 33 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].mesh_strain" valueReference="711" description="fraction of the strain energy of mode 33 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].bearing_strain" valueReference="712" description="fraction of the strain energy of mode 33 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[33].part" valueReference="713" description="part with the largest share of the kinetic energy of mode 33: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].frequency" valueReference="714" description="natural frequency 34 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].torsional" valueReference="715" description="fraction of the kinetic energy of mode 34 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].lateral" valueReference="716" description="fraction of the kinetic energy of mode 34 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].axial" valueReference="717" description="fraction of the kinetic energy of mode 34 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].tilt" valueReference="718" description="fraction of the kinetic energy of mode 34 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].mesh_strain" valueReference="719" description="fraction of the strain energy of mode 34 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].bearing_strain" valueReference="720" description="fraction of the strain energy of mode 34 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[34].part" valueReference="721" description="part with the largest share of the kinetic energy of mode 34: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].frequency" valueReference="722" description="natural frequency 35 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].torsional" valueReference="723" description="fraction of the kinetic energy of mode 35 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].lateral" valueReference="724" description="fraction of the kinetic energy of mode 35 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].axial" valueReference="725" description="fraction of the kinetic energy of mode 35 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].tilt" valueReference="726" description="fraction of the kinetic energy of mode 35 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].mesh_strain" valueReference="727" description="fraction of the strain energy of mode 35 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].bearing_strain" valueReference="728" description="fraction of the strain energy of mode 35 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[35].part" valueReference="729" description="part with the largest share of the kinetic energy of mode 35: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].frequency" valueReference="730" description="natural frequency 36 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].torsional" valueReference="731" description="fraction of the kinetic energy of mode 36 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].lateral" valueReference="732" description="fraction of the kinetic energy of mode 36 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].axial" valueReference="733" description="fraction of the kinetic energy of mode 36 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].tilt" valueReference="734" description="fraction of the kinetic energy of mode 36 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].mesh_strain" valueReference="735" description="fraction of the strain energy of mode 36 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].bearing_strain" valueReference="736" description="fraction of the strain energy of mode 36 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[36].part" valueReference="737" description="part with the largest share of the kinetic energy of mode 36: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].frequency" valueReference="738" description="natural frequency 37 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].torsional" valueReference="739" description="fraction of the kinetic energy of mode 37 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].lateral" valueReference="740" description="fraction of the kinetic energy of mode 37 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].axial" valueReference="741" description="fraction of the kinetic energy of mode 37 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].tilt" valueReference="742" description="fraction of the kinetic energy of mode 37 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].mesh_strain" valueReference="743" description="fraction of the strain energy of mode 37 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].bearing_strain" valueReference="744" description="fraction of the strain energy of mode 37 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[37].part" valueReference="745" description="part with the largest share of the kinetic energy of mode 37: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].frequency" valueReference="746" description="natural frequency 38 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].torsional" valueReference="747" description="fraction of the kinetic energy of mode 38 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].lateral" valueReference="748" description="fraction of the kinetic energy of mode 38 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].axial" valueReference="749" description="fraction of the kinetic energy of mode 38 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].tilt" valueReference="750" description="fraction of the kinetic energy of mode 38 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].mesh_strain" valueReference="751" description="fraction of the strain energy of mode 38 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].bearing_strain" valueReference="752" description="fraction of the strain energy of mode 38 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[38].part" valueReference="753" description="part with the largest share of the kinetic energy of mode 38: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].frequency" valueReference="754" description="natural frequency 39 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].torsional" valueReference="755" description="fraction of the kinetic energy of mode 39 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].lateral" valueReference="756" description="fraction of the kinetic energy of mode 39 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].axial" valueReference="757" description="fraction of the kinetic energy of mode 39 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].tilt" valueReference="758" description="fraction of the kinetic energy of mode 39 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].mesh_strain" valueReference="759" description="fraction of the strain energy of mode 39 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].bearing_strain" valueReference="760" description="fraction of the strain energy of mode 39 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[39].part" valueReference="761" description="part with the largest share of the kinetic energy of mode 39: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].frequency" valueReference="762" description="natural frequency 40 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].torsional" valueReference="763" description="fraction of the kinetic energy of mode 40 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].lateral" valueReference="764" description="fraction of the kinetic energy of mode 40 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].axial" valueReference="765" description="fraction of the kinetic energy of mode 40 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].tilt" valueReference="766" description="fraction of the kinetic energy of mode 40 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].mesh_strain" valueReference="767" description="fraction of the strain energy of mode 40 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].bearing_strain" valueReference="768" description="fraction of the strain energy of mode 40 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[40].part" valueReference="769" description="part with the largest share of the kinetic energy of mode 40: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].frequency" valueReference="770" description="natural frequency 41 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].torsional" valueReference="771" description="fraction of the kinetic energy of mode 41 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].lateral" valueReference="772" description="fraction of the kinetic energy of mode 41 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].axial" valueReference="773" description="fraction of the kinetic energy of mode 41 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].tilt" valueReference="774" description="fraction of the kinetic energy of mode 41 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].mesh_strain" valueReference="775" description="fraction of the strain energy of mode 41 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].bearing_strain" valueReference="776" description="fraction of the strain energy of mode 41 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[41].part" valueReference="777" description="part with the largest share of the kinetic energy of mode 41: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].frequency" valueReference="778" description="natural frequency 42 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].torsional" valueReference="779" description="fraction of the kinetic energy of mode 42 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].lateral" valueReference="780" description="fraction of the kinetic energy of mode 42 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].axial" valueReference="781" description="fraction of the kinetic energy of mode 42 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].tilt" valueReference="782" description="fraction of the kinetic energy of mode 42 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].mesh_strain" valueReference="783" description="fraction of the strain energy of mode 42 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].bearing_strain" valueReference="784" description="fraction of the strain energy of mode 42 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[42].part" valueReference="785" description="part with the largest share of the kinetic energy of mode 42: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].frequency" valueReference="786" description="natural frequency 43 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].torsional" valueReference="787" description="fraction of the kinetic energy of mode 43 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].lateral" valueReference="788" description="fraction of the kinetic energy of mode 43 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].axial" valueReference="789" description="fraction of the kinetic energy of mode 43 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].tilt" valueReference="790" description="fraction of the kinetic energy of mode 43 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].mesh_strain" valueReference="791" description="fraction of the strain energy of mode 43 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].bearing_strain" valueReference="792" description="fraction of the strain energy of mode 43 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[43].part" valueReference="793" description="part with the largest share of the kinetic energy of mode 43: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].frequency" valueReference="794" description="natural frequency 44 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].torsional" valueReference="795" description="fraction of the kinetic energy of mode 44 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].lateral" valueReference="796" description="fraction of the kinetic energy of mode 44 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].axial" valueReference="797" description="fraction of the kinetic energy of mode 44 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].tilt" valueReference="798" description="fraction of the kinetic energy of mode 44 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].mesh_strain" valueReference="799" description="fraction of the strain energy of mode 44 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].bearing_strain" valueReference="800" description="fraction of the strain energy of mode 44 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[44].part" valueReference="801" description="part with the largest share of the kinetic energy of mode 44: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].frequency" valueReference="802" description="natural frequency 45 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].torsional" valueReference="803" description="fraction of the kinetic energy of mode 45 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].lateral" valueReference="804" description="fraction of the kinetic energy of mode 45 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].axial" valueReference="805" description="fraction of the kinetic energy of mode 45 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].tilt" valueReference="806" description="fraction of the kinetic energy of mode 45 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].mesh_strain" valueReference="807" description="fraction of the strain energy of mode 45 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].bearing_strain" valueReference="808" description="fraction of the strain energy of mode 45 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[45].part" valueReference="809" description="part with the largest share of the kinetic energy of mode 45: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].frequency" valueReference="810" description="natural frequency 46 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].torsional" valueReference="811" description="fraction of the kinetic energy of mode 46 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].lateral" valueReference="812" description="fraction of the kinetic energy of mode 46 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].axial" valueReference="813" description="fraction of the kinetic energy of mode 46 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].tilt" valueReference="814" description="fraction of the kinetic energy of mode 46 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].mesh_strain" valueReference="815" description="fraction of the strain energy of mode 46 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].bearing_strain" valueReference="816" description="fraction of the strain energy of mode 46 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[46].part" valueReference="817" description="part with the largest share of the kinetic energy of mode 46: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].frequency" valueReference="818" description="natural frequency 47 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].torsional" valueReference="819" description="fraction of the kinetic energy of mode 47 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].lateral" valueReference="820" description="fraction of the kinetic energy of mode 47 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].axial" valueReference="821" description="fraction of the kinetic energy of mode 47 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].tilt" valueReference="822" description="fraction of the kinetic energy of mode 47 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].mesh_strain" valueReference="823" description="fraction of the strain energy of mode 47 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].bearing_strain" valueReference="824" description="fraction of the strain energy of mode 47 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[47].part" valueReference="825" description="part with the largest share of the kinetic energy of mode 47: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].frequency" valueReference="826" description="natural frequency 48 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].torsional" valueReference="827" description="fraction of the kinetic energy of mode 48 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].lateral" valueReference="828" description="fraction of the kinetic energy of mode 48 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].axial" valueReference="829" description="fraction of the kinetic energy of mode 48 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].tilt" valueReference="830" description="fraction of the kinetic energy of mode 48 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].mesh_strain" valueReference="831" description="fraction of the strain energy of mode 48 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].bearing_strain" valueReference="832" description="fraction of the strain energy of mode 48 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[48].part" valueReference="833" description="part with the largest share of the kinetic energy of mode 48: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].frequency" valueReference="834" description="natural frequency 49 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].torsional" valueReference="835" description="fraction of the kinetic energy of mode 49 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].lateral" valueReference="836" description="fraction of the kinetic energy of mode 49 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].axial" valueReference="837" description="fraction of the kinetic energy of mode 49 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].tilt" valueReference="838" description="fraction of the kinetic energy of mode 49 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].mesh_strain" valueReference="839" description="fraction of the strain energy of mode 49 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].bearing_strain" valueReference="840" description="fraction of the strain energy of mode 49 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[49].part" valueReference="841" description="part with the largest share of the kinetic energy of mode 49: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].frequency" valueReference="842" description="natural frequency 50 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].torsional" valueReference="843" description="fraction of the kinetic energy of mode 50 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].lateral" valueReference="844" description="fraction of the kinetic energy of mode 50 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].axial" valueReference="845" description="fraction of the kinetic energy of mode 50 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].tilt" valueReference="846" description="fraction of the kinetic energy of mode 50 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].mesh_strain" valueReference="847" description="fraction of the strain energy of mode 50 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].bearing_strain" valueReference="848" description="fraction of the strain energy of mode 50 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[50].part" valueReference="849" description="part with the largest share of the kinetic energy of mode 50: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].frequency" valueReference="850" description="natural frequency 51 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].torsional" valueReference="851" description="fraction of the kinetic energy of mode 51 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].lateral" valueReference="852" description="fraction of the kinetic energy of mode 51 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].axial" valueReference="853" description="fraction of the kinetic energy of mode 51 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].tilt" valueReference="854" description="fraction of the kinetic energy of mode 51 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].mesh_strain" valueReference="855" description="fraction of the strain energy of mode 51 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].bearing_strain" valueReference="856" description="fraction of the strain energy of mode 51 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[51].part" valueReference="857" description="part with the largest share of the kinetic energy of mode 51: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].frequency" valueReference="858" description="natural frequency 52 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].torsional" valueReference="859" description="fraction of the kinetic energy of mode 52 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].lateral" valueReference="860" description="fraction of the kinetic energy of mode 52 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].axial" valueReference="861" description="fraction of the kinetic energy of mode 52 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].tilt" valueReference="862" description="fraction of the kinetic energy of mode 52 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].mesh_strain" valueReference="863" description="fraction of the strain energy of mode 52 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].bearing_strain" valueReference="864" description="fraction of the strain energy of mode 52 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[52].part" valueReference="865" description="part with the largest share of the kinetic energy of mode 52: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].frequency" valueReference="866" description="natural frequency 53 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].torsional" valueReference="867" description="fraction of the kinetic energy of mode 53 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].lateral" valueReference="868" description="fraction of the kinetic energy of mode 53 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].axial" valueReference="869" description="fraction of the kinetic energy of mode 53 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].tilt" valueReference="870" description="fraction of the kinetic energy of mode 53 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].mesh_strain" valueReference="871" description="fraction of the strain energy of mode 53 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].bearing_strain" valueReference="872" description="fraction of the strain energy of mode 53 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[53].part" valueReference="873" description="part with the largest share of the kinetic energy of mode 53: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].frequency" valueReference="874" description="natural frequency 54 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].torsional" valueReference="875" description="fraction of the kinetic energy of mode 54 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].lateral" valueReference="876" description="fraction of the kinetic energy of mode 54 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].axial" valueReference="877" description="fraction of the kinetic energy of mode 54 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].tilt" valueReference="878" description="fraction of the kinetic energy of mode 54 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].mesh_strain" valueReference="879" description="fraction of the strain energy of mode 54 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].bearing_strain" valueReference="880" description="fraction of the strain energy of mode 54 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[54].part" valueReference="881" description="part with the largest share of the kinetic energy of mode 54: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].frequency" valueReference="882" description="natural frequency 55 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].torsional" valueReference="883" description="fraction of the kinetic energy of mode 55 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].lateral" valueReference="884" description="fraction of the kinetic energy of mode 55 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].axial" valueReference="885" description="fraction of the kinetic energy of mode 55 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].tilt" valueReference="886" description="fraction of the kinetic energy of mode 55 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].mesh_strain" valueReference="887" description="fraction of the strain energy of mode 55 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].bearing_strain" valueReference="888" description="fraction of the strain energy of mode 55 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[55].part" valueReference="889" description="part with the largest share of the kinetic energy of mode 55: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].frequency" valueReference="890" description="natural frequency 56 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].torsional" valueReference="891" description="fraction of the kinetic energy of mode 56 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].lateral" valueReference="892" description="fraction of the kinetic energy of mode 56 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].axial" valueReference="893" description="fraction of the kinetic energy of mode 56 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].tilt" valueReference="894" description="fraction of the kinetic energy of mode 56 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].mesh_strain" valueReference="895" description="fraction of the strain energy of mode 56 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].bearing_strain" valueReference="896" description="fraction of the strain energy of mode 56 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[56].part" valueReference="897" description="part with the largest share of the kinetic energy of mode 56: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].frequency" valueReference="898" description="natural frequency 57 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].torsional" valueReference="899" description="fraction of the kinetic energy of mode 57 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].lateral" valueReference="900" description="fraction of the kinetic energy of mode 57 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].axial" valueReference="901" description="fraction of the kinetic energy of mode 57 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].tilt" valueReference="902" description="fraction of the kinetic energy of mode 57 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].mesh_strain" valueReference="903" description="fraction of the strain energy of mode 57 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].bearing_strain" valueReference="904" description="fraction of the strain energy of mode 57 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[57].part" valueReference="905" description="part with the largest share of the kinetic energy of mode 57: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].frequency" valueReference="906" description="natural frequency 58 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].torsional" valueReference="907" description="fraction of the kinetic energy of mode 58 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].lateral" valueReference="908" description="fraction of the kinetic energy of mode 58 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].axial" valueReference="909" description="fraction of the kinetic energy of mode 58 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].tilt" valueReference="910" description="fraction of the kinetic energy of mode 58 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].mesh_strain" valueReference="911" description="fraction of the strain energy of mode 58 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].bearing_strain" valueReference="912" description="fraction of the strain energy of mode 58 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[58].part" valueReference="913" description="part with the largest share of the kinetic energy of mode 58: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].frequency" valueReference="914" description="natural frequency 59 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].torsional" valueReference="915" description="fraction of the kinetic energy of mode 59 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].lateral" valueReference="916" description="fraction of the kinetic energy of mode 59 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].axial" valueReference="917" description="fraction of the kinetic energy of mode 59 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].tilt" valueReference="918" description="fraction of the kinetic energy of mode 59 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].mesh_strain" valueReference="919" description="fraction of the strain energy of mode 59 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].bearing_strain" valueReference="920" description="fraction of the strain energy of mode 59 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[59].part" valueReference="921" description="part with the largest share of the kinetic energy of mode 59: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].frequency" valueReference="922" description="natural frequency 60 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].torsional" valueReference="923" description="fraction of the kinetic energy of mode 60 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].lateral" valueReference="924" description="fraction of the kinetic energy of mode 60 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].axial" valueReference="925" description="fraction of the kinetic energy of mode 60 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].tilt" valueReference="926" description="fraction of the kinetic energy of mode 60 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].mesh_strain" valueReference="927" description="fraction of the strain energy of mode 60 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].bearing_strain" valueReference="928" description="fraction of the strain energy of mode 60 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[60].part" valueReference="929" description="part with the largest share of the kinetic energy of mode 60: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].frequency" valueReference="930" description="natural frequency 61 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].torsional" valueReference="931" description="fraction of the kinetic energy of mode 61 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].lateral" valueReference="932" description="fraction of the kinetic energy of mode 61 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].axial" valueReference="933" description="fraction of the kinetic energy of mode 61 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].tilt" valueReference="934" description="fraction of the kinetic energy of mode 61 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].mesh_strain" valueReference="935" description="fraction of the strain energy of mode 61 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].bearing_strain" valueReference="936" description="fraction of the strain energy of mode 61 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[61].part" valueReference="937" description="part with the largest share of the kinetic energy of mode 61: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].frequency" valueReference="938" description="natural frequency 62 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].torsional" valueReference="939" description="fraction of the kinetic energy of mode 62 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].lateral" valueReference="940" description="fraction of the kinetic energy of mode 62 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].axial" valueReference="941" description="fraction of the kinetic energy of mode 62 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].tilt" valueReference="942" description="fraction of the kinetic energy of mode 62 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].mesh_strain" valueReference="943" description="fraction of the strain energy of mode 62 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].bearing_strain" valueReference="944" description="fraction of the strain energy of mode 62 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[62].part" valueReference="945" description="part with the largest share of the kinetic energy of mode 62: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].frequency" valueReference="946" description="natural frequency 63 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].torsional" valueReference="947" description="fraction of the kinetic energy of mode 63 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].lateral" valueReference="948" description="fraction of the kinetic energy of mode 63 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].axial" valueReference="949" description="fraction of the kinetic energy of mode 63 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].tilt" valueReference="950" description="fraction of the kinetic energy of mode 63 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].mesh_strain" valueReference="951" description="fraction of the strain energy of mode 63 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].bearing_strain" valueReference="952" description="fraction of the strain energy of mode 63 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[63].part" valueReference="953" description="part with the largest share of the kinetic energy of mode 63: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].frequency" valueReference="954" description="natural frequency 64 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].torsional" valueReference="955" description="fraction of the kinetic energy of mode 64 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].lateral" valueReference="956" description="fraction of the kinetic energy of mode 64 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].axial" valueReference="957" description="fraction of the kinetic energy of mode 64 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].tilt" valueReference="958" description="fraction of the kinetic energy of mode 64 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].mesh_strain" valueReference="959" description="fraction of the strain energy of mode 64 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].bearing_strain" valueReference="960" description="fraction of the strain energy of mode 64 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[64].part" valueReference="961" description="part with the largest share of the kinetic energy of mode 64: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].frequency" valueReference="962" description="natural frequency 65 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].torsional" valueReference="963" description="fraction of the kinetic energy of mode 65 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].lateral" valueReference="964" description="fraction of the kinetic energy of mode 65 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].axial" valueReference="965" description="fraction of the kinetic energy of mode 65 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].tilt" valueReference="966" description="fraction of the kinetic energy of mode 65 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].mesh_strain" valueReference="967" description="fraction of the strain energy of mode 65 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].bearing_strain" valueReference="968" description="fraction of the strain energy of mode 65 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[65].part" valueReference="969" description="part with the largest share of the kinetic energy of mode 65: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].frequency" valueReference="970" description="natural frequency 66 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].torsional" valueReference="971" description="fraction of the kinetic energy of mode 66 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].lateral" valueReference="972" description="fraction of the kinetic energy of mode 66 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].axial" valueReference="973" description="fraction of the kinetic energy of mode 66 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].tilt" valueReference="974" description="fraction of the kinetic energy of mode 66 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].mesh_strain" valueReference="975" description="fraction of the strain energy of mode 66 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].bearing_strain" valueReference="976" description="fraction of the strain energy of mode 66 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[66].part" valueReference="977" description="part with the largest share of the kinetic energy of mode 66: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].frequency" valueReference="978" description="natural frequency 67 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].torsional" valueReference="979" description="fraction of the kinetic energy of mode 67 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].lateral" valueReference="980" description="fraction of the kinetic energy of mode 67 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].axial" valueReference="981" description="fraction of the kinetic energy of mode 67 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].tilt" valueReference="982" description="fraction of the kinetic energy of mode 67 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].mesh_strain" valueReference="983" description="fraction of the strain energy of mode 67 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].bearing_strain" valueReference="984" description="fraction of the strain energy of mode 67 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[67].part" valueReference="985" description="part with the largest share of the kinetic energy of mode 67: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].frequency" valueReference="986" description="natural frequency 68 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].torsional" valueReference="987" description="fraction of the kinetic energy of mode 68 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].lateral" valueReference="988" description="fraction of the kinetic energy of mode 68 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].axial" valueReference="989" description="fraction of the kinetic energy of mode 68 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].tilt" valueReference="990" description="fraction of the kinetic energy of mode 68 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].mesh_strain" valueReference="991" description="fraction of the strain energy of mode 68 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].bearing_strain" valueReference="992" description="fraction of the strain energy of mode 68 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[68].part" valueReference="993" description="part with the largest share of the kinetic energy of mode 68: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].frequency" valueReference="994" description="natural frequency 69 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].torsional" valueReference="995" description="fraction of the kinetic energy of mode 69 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].lateral" valueReference="996" description="fraction of the kinetic energy of mode 69 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].axial" valueReference="997" description="fraction of the kinetic energy of mode 69 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].tilt" valueReference="998" description="fraction of the kinetic energy of mode 69 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].mesh_strain" valueReference="999" description="fraction of the strain energy of mode 69 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].bearing_strain" valueReference="1000" description="fraction of the strain energy of mode 69 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[69].part" valueReference="1001" description="part with the largest share of the kinetic energy of mode 69: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].frequency" valueReference="1002" description="natural frequency 70 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].torsional" valueReference="1003" description="fraction of the kinetic energy of mode 70 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].lateral" valueReference="1004" description="fraction of the kinetic energy of mode 70 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].axial" valueReference="1005" description="fraction of the kinetic energy of mode 70 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].tilt" valueReference="1006" description="fraction of the kinetic energy of mode 70 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].mesh_strain" valueReference="1007" description="fraction of the strain energy of mode 70 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].bearing_strain" valueReference="1008" description="fraction of the strain energy of mode 70 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[70].part" valueReference="1009" description="part with the largest share of the kinetic energy of mode 70: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].frequency" valueReference="1010" description="natural frequency 71 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].torsional" valueReference="1011" description="fraction of the kinetic energy of mode 71 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].lateral" valueReference="1012" description="fraction of the kinetic energy of mode 71 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].axial" valueReference="1013" description="fraction of the kinetic energy of mode 71 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].tilt" valueReference="1014" description="fraction of the kinetic energy of mode 71 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].mesh_strain" valueReference="1015" description="fraction of the strain energy of mode 71 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].bearing_strain" valueReference="1016" description="fraction of the strain energy of mode 71 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[71].part" valueReference="1017" description="part with the largest share of the kinetic energy of mode 71: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].frequency" valueReference="1018" description="natural frequency 72 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].torsional" valueReference="1019" description="fraction of the kinetic energy of mode 72 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].lateral" valueReference="1020" description="fraction of the kinetic energy of mode 72 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].axial" valueReference="1021" description="fraction of the kinetic energy of mode 72 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].tilt" valueReference="1022" description="fraction of the kinetic energy of mode 72 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].mesh_strain" valueReference="1023" description="fraction of the strain energy of mode 72 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].bearing_strain" valueReference="1024" description="fraction of the strain energy of mode 72 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[72].part" valueReference="1025" description="part with the largest share of the kinetic energy of mode 72: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].frequency" valueReference="1026" description="natural frequency 73 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].torsional" valueReference="1027" description="fraction of the kinetic energy of mode 73 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].lateral" valueReference="1028" description="fraction of the kinetic energy of mode 73 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].axial" valueReference="1029" description="fraction of the kinetic energy of mode 73 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].tilt" valueReference="1030" description="fraction of the kinetic energy of mode 73 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].mesh_strain" valueReference="1031" description="fraction of the strain energy of mode 73 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].bearing_strain" valueReference="1032" description="fraction of the strain energy of mode 73 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[73].part" valueReference="1033" description="part with the largest share of the kinetic energy of mode 73: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].frequency" valueReference="1034" description="natural frequency 74 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].torsional" valueReference="1035" description="fraction of the kinetic energy of mode 74 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].lateral" valueReference="1036" description="fraction of the kinetic energy of mode 74 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].axial" valueReference="1037" description="fraction of the kinetic energy of mode 74 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].tilt" valueReference="1038" description="fraction of the kinetic energy of mode 74 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].mesh_strain" valueReference="1039" description="fraction of the strain energy of mode 74 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].bearing_strain" valueReference="1040" description="fraction of the strain energy of mode 74 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[74].part" valueReference="1041" description="part with the largest share of the kinetic energy of mode 74: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].frequency" valueReference="1042" description="natural frequency 75 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].torsional" valueReference="1043" description="fraction of the kinetic energy of mode 75 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].lateral" valueReference="1044" description="fraction of the kinetic energy of mode 75 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].axial" valueReference="1045" description="fraction of the kinetic energy of mode 75 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].tilt" valueReference="1046" description="fraction of the kinetic energy of mode 75 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].mesh_strain" valueReference="1047" description="fraction of the strain energy of mode 75 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].bearing_strain" valueReference="1048" description="fraction of the strain energy of mode 75 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[75].part" valueReference="1049" description="part with the largest share of the kinetic energy of mode 75: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].frequency" valueReference="1050" description="natural frequency 76 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].torsional" valueReference="1051" description="fraction of the kinetic energy of mode 76 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].lateral" valueReference="1052" description="fraction of the kinetic energy of mode 76 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].axial" valueReference="1053" description="fraction of the kinetic energy of mode 76 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].tilt" valueReference="1054" description="fraction of the kinetic energy of mode 76 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].mesh_strain" valueReference="1055" description="fraction of the strain energy of mode 76 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].bearing_strain" valueReference="1056" description="fraction of the strain energy of mode 76 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[76].part" valueReference="1057" description="part with the largest share of the kinetic energy of mode 76: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].frequency" valueReference="1058" description="natural frequency 77 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].torsional" valueReference="1059" description="fraction of the kinetic energy of mode 77 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].lateral" valueReference="1060" description="fraction of the kinetic energy of mode 77 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].axial" valueReference="1061" description="fraction of the kinetic energy of mode 77 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].tilt" valueReference="1062" description="fraction of the kinetic energy of mode 77 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].mesh_strain" valueReference="1063" description="fraction of the strain energy of mode 77 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].bearing_strain" valueReference="1064" description="fraction of the strain energy of mode 77 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[77].part" valueReference="1065" description="part with the largest share of the kinetic energy of mode 77: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].frequency" valueReference="1066" description="natural frequency 78 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].torsional" valueReference="1067" description="fraction of the kinetic energy of mode 78 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].lateral" valueReference="1068" description="fraction of the kinetic energy of mode 78 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].axial" valueReference="1069" description="fraction of the kinetic energy of mode 78 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].tilt" valueReference="1070" description="fraction of the kinetic energy of mode 78 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].mesh_strain" valueReference="1071" description="fraction of the strain energy of mode 78 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].bearing_strain" valueReference="1072" description="fraction of the strain energy of mode 78 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[78].part" valueReference="1073" description="part with the largest share of the kinetic energy of mode 78: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].frequency" valueReference="1074" description="natural frequency 79 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].torsional" valueReference="1075" description="fraction of the kinetic energy of mode 79 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].lateral" valueReference="1076" description="fraction of the kinetic energy of mode 79 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].axial" valueReference="1077" description="fraction of the kinetic energy of mode 79 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].tilt" valueReference="1078" description="fraction of the kinetic energy of mode 79 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].mesh_strain" valueReference="1079" description="fraction of the strain energy of mode 79 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].bearing_strain" valueReference="1080" description="fraction of the strain energy of mode 79 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[79].part" valueReference="1081" description="part with the largest share of the kinetic energy of mode 79: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].frequency" valueReference="1082" description="natural frequency 80 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].torsional" valueReference="1083" description="fraction of the kinetic energy of mode 80 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].lateral" valueReference="1084" description="fraction of the kinetic energy of mode 80 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].axial" valueReference="1085" description="fraction of the kinetic energy of mode 80 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].tilt" valueReference="1086" description="fraction of the kinetic energy of mode 80 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].mesh_strain" valueReference="1087" description="fraction of the strain energy of mode 80 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].bearing_strain" valueReference="1088" description="fraction of the strain energy of mode 80 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[80].part" valueReference="1089" description="part with the largest share of the kinetic energy of mode 80: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].frequency" valueReference="1090" description="natural frequency 81 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].torsional" valueReference="1091" description="fraction of the kinetic energy of mode 81 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].lateral" valueReference="1092" description="fraction of the kinetic energy of mode 81 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].axial" valueReference="1093" description="fraction of the kinetic energy of mode 81 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].tilt" valueReference="1094" description="fraction of the kinetic energy of mode 81 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].mesh_strain" valueReference="1095" description="fraction of the strain energy of mode 81 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].bearing_strain" valueReference="1096" description="fraction of the strain energy of mode 81 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[81].part" valueReference="1097" description="part with the largest share of the kinetic energy of mode 81: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].frequency" valueReference="1098" description="natural frequency 82 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].torsional" valueReference="1099" description="fraction of the kinetic energy of mode 82 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].lateral" valueReference="1100" description="fraction of the kinetic energy of mode 82 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].axial" valueReference="1101" description="fraction of the kinetic energy of mode 82 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].tilt" valueReference="1102" description="fraction of the kinetic energy of mode 82 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].mesh_strain" valueReference="1103" description="fraction of the strain energy of mode 82 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].bearing_strain" valueReference="1104" description="fraction of the strain energy of mode 82 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[82].part" valueReference="1105" description="part with the largest share of the kinetic energy of mode 82: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].frequency" valueReference="1106" description="natural frequency 83 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].torsional" valueReference="1107" description="fraction of the kinetic energy of mode 83 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].lateral" valueReference="1108" description="fraction of the kinetic energy of mode 83 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].axial" valueReference="1109" description="fraction of the kinetic energy of mode 83 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].tilt" valueReference="1110" description="fraction of the kinetic energy of mode 83 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].mesh_strain" valueReference="1111" description="fraction of the strain energy of mode 83 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].bearing_strain" valueReference="1112" description="fraction of the strain energy of mode 83 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[83].part" valueReference="1113" description="part with the largest share of the kinetic energy of mode 83: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].frequency" valueReference="1114" description="natural frequency 84 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].torsional" valueReference="1115" description="fraction of the kinetic energy of mode 84 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].lateral" valueReference="1116" description="fraction of the kinetic energy of mode 84 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].axial" valueReference="1117" description="fraction of the kinetic energy of mode 84 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].tilt" valueReference="1118" description="fraction of the kinetic energy of mode 84 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].mesh_strain" valueReference="1119" description="fraction of the strain energy of mode 84 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].bearing_strain" valueReference="1120" description="fraction of the strain energy of mode 84 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[84].part" valueReference="1121" description="part with the largest share of the kinetic energy of mode 84: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].frequency" valueReference="1122" description="natural frequency 85 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].torsional" valueReference="1123" description="fraction of the kinetic energy of mode 85 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].lateral" valueReference="1124" description="fraction of the kinetic energy of mode 85 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].axial" valueReference="1125" description="fraction of the kinetic energy of mode 85 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].tilt" valueReference="1126" description="fraction of the kinetic energy of mode 85 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].mesh_strain" valueReference="1127" description="fraction of the strain energy of mode 85 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].bearing_strain" valueReference="1128" description="fraction of the strain energy of mode 85 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[85].part" valueReference="1129" description="part with the largest share of the kinetic energy of mode 85: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].frequency" valueReference="1130" description="natural frequency 86 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].torsional" valueReference="1131" description="fraction of the kinetic energy of mode 86 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].lateral" valueReference="1132" description="fraction of the kinetic energy of mode 86 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].axial" valueReference="1133" description="fraction of the kinetic energy of mode 86 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].tilt" valueReference="1134" description="fraction of the kinetic energy of mode 86 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].mesh_strain" valueReference="1135" description="fraction of the strain energy of mode 86 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].bearing_strain" valueReference="1136" description="fraction of the strain energy of mode 86 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[86].part" valueReference="1137" description="part with the largest share of the kinetic energy of mode 86: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].frequency" valueReference="1138" description="natural frequency 87 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].torsional" valueReference="1139" description="fraction of the kinetic energy of mode 87 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].lateral" valueReference="1140" description="fraction of the kinetic energy of mode 87 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].axial" valueReference="1141" description="fraction of the kinetic energy of mode 87 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].tilt" valueReference="1142" description="fraction of the kinetic energy of mode 87 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].mesh_strain" valueReference="1143" description="fraction of the strain energy of mode 87 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].bearing_strain" valueReference="1144" description="fraction of the strain energy of mode 87 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[87].part" valueReference="1145" description="part with the largest share of the kinetic energy of mode 87: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].frequency" valueReference="1146" description="natural frequency 88 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].torsional" valueReference="1147" description="fraction of the kinetic energy of mode 88 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].lateral" valueReference="1148" description="fraction of the kinetic energy of mode 88 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].axial" valueReference="1149" description="fraction of the kinetic energy of mode 88 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].tilt" valueReference="1150" description="fraction of the kinetic energy of mode 88 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].mesh_strain" valueReference="1151" description="fraction of the strain energy of mode 88 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].bearing_strain" valueReference="1152" description="fraction of the strain energy of mode 88 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[88].part" valueReference="1153" description="part with the largest share of the kinetic energy of mode 88: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].frequency" valueReference="1154" description="natural frequency 89 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].torsional" valueReference="1155" description="fraction of the kinetic energy of mode 89 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].lateral" valueReference="1156" description="fraction of the kinetic energy of mode 89 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].axial" valueReference="1157" description="fraction of the kinetic energy of mode 89 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].tilt" valueReference="1158" description="fraction of the kinetic energy of mode 89 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].mesh_strain" valueReference="1159" description="fraction of the strain energy of mode 89 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].bearing_strain" valueReference="1160" description="fraction of the strain energy of mode 89 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[89].part" valueReference="1161" description="part with the largest share of the kinetic energy of mode 89: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].frequency" valueReference="1162" description="natural frequency 90 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].torsional" valueReference="1163" description="fraction of the kinetic energy of mode 90 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].lateral" valueReference="1164" description="fraction of the kinetic energy of mode 90 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].axial" valueReference="1165" description="fraction of the kinetic energy of mode 90 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].tilt" valueReference="1166" description="fraction of the kinetic energy of mode 90 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].mesh_strain" valueReference="1167" description="fraction of the strain energy of mode 90 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].bearing_strain" valueReference="1168" description="fraction of the strain energy of mode 90 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[90].part" valueReference="1169" description="part with the largest share of the kinetic energy of mode 90: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].frequency" valueReference="1170" description="natural frequency 91 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].torsional" valueReference="1171" description="fraction of the kinetic energy of mode 91 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].lateral" valueReference="1172" description="fraction of the kinetic energy of mode 91 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].axial" valueReference="1173" description="fraction of the kinetic energy of mode 91 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].tilt" valueReference="1174" description="fraction of the kinetic energy of mode 91 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].mesh_strain" valueReference="1175" description="fraction of the strain energy of mode 91 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].bearing_strain" valueReference="1176" description="fraction of the strain energy of mode 91 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[91].part" valueReference="1177" description="part with the largest share of the kinetic energy of mode 91: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].frequency" valueReference="1178" description="natural frequency 92 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].torsional" valueReference="1179" description="fraction of the kinetic energy of mode 92 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].lateral" valueReference="1180" description="fraction of the kinetic energy of mode 92 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].axial" valueReference="1181" description="fraction of the kinetic energy of mode 92 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].tilt" valueReference="1182" description="fraction of the kinetic energy of mode 92 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].mesh_strain" valueReference="1183" description="fraction of the strain energy of mode 92 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].bearing_strain" valueReference="1184" description="fraction of the strain energy of mode 92 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[92].part" valueReference="1185" description="part with the largest share of the kinetic energy of mode 92: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].frequency" valueReference="1186" description="natural frequency 93 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].torsional" valueReference="1187" description="fraction of the kinetic energy of mode 93 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].lateral" valueReference="1188" description="fraction of the kinetic energy of mode 93 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].axial" valueReference="1189" description="fraction of the kinetic energy of mode 93 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].tilt" valueReference="1190" description="fraction of the kinetic energy of mode 93 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].mesh_strain" valueReference="1191" description="fraction of the strain energy of mode 93 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].bearing_strain" valueReference="1192" description="fraction of the strain energy of mode 93 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[93].part" valueReference="1193" description="part with the largest share of the kinetic energy of mode 93: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].frequency" valueReference="1194" description="natural frequency 94 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].torsional" valueReference="1195" description="fraction of the kinetic energy of mode 94 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].lateral" valueReference="1196" description="fraction of the kinetic energy of mode 94 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].axial" valueReference="1197" description="fraction of the kinetic energy of mode 94 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].tilt" valueReference="1198" description="fraction of the kinetic energy of mode 94 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].mesh_strain" valueReference="1199" description="fraction of the strain energy of mode 94 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].bearing_strain" valueReference="1200" description="fraction of the strain energy of mode 94 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[94].part" valueReference="1201" description="part with the largest share of the kinetic energy of mode 94: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].frequency" valueReference="1202" description="natural frequency 95 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].torsional" valueReference="1203" description="fraction of the kinetic energy of mode 95 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].lateral" valueReference="1204" description="fraction of the kinetic energy of mode 95 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].axial" valueReference="1205" description="fraction of the kinetic energy of mode 95 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].tilt" valueReference="1206" description="fraction of the kinetic energy of mode 95 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].mesh_strain" valueReference="1207" description="fraction of the strain energy of mode 95 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].bearing_strain" valueReference="1208" description="fraction of the strain energy of mode 95 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[95].part" valueReference="1209" description="part with the largest share of the kinetic energy of mode 95: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].frequency" valueReference="1210" description="natural frequency 96 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].torsional" valueReference="1211" description="fraction of the kinetic energy of mode 96 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].lateral" valueReference="1212" description="fraction of the kinetic energy of mode 96 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].axial" valueReference="1213" description="fraction of the kinetic energy of mode 96 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].tilt" valueReference="1214" description="fraction of the kinetic energy of mode 96 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].mesh_strain" valueReference="1215" description="fraction of the strain energy of mode 96 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].bearing_strain" valueReference="1216" description="fraction of the strain energy of mode 96 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[96].part" valueReference="1217" description="part with the largest share of the kinetic energy of mode 96: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].frequency" valueReference="1218" description="natural frequency 97 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].torsional" valueReference="1219" description="fraction of the kinetic energy of mode 97 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].lateral" valueReference="1220" description="fraction of the kinetic energy of mode 97 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].axial" valueReference="1221" description="fraction of the kinetic energy of mode 97 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].tilt" valueReference="1222" description="fraction of the kinetic energy of mode 97 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].mesh_strain" valueReference="1223" description="fraction of the strain energy of mode 97 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].bearing_strain" valueReference="1224" description="fraction of the strain energy of mode 97 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[97].part" valueReference="1225" description="part with the largest share of the kinetic energy of mode 97: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].frequency" valueReference="1226" description="natural frequency 98 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].torsional" valueReference="1227" description="fraction of the kinetic energy of mode 98 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].lateral" valueReference="1228" description="fraction of the kinetic energy of mode 98 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].axial" valueReference="1229" description="fraction of the kinetic energy of mode 98 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].tilt" valueReference="1230" description="fraction of the kinetic energy of mode 98 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].mesh_strain" valueReference="1231" description="fraction of the strain energy of mode 98 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].bearing_strain" valueReference="1232" description="fraction of the strain energy of mode 98 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[98].part" valueReference="1233" description="part with the largest share of the kinetic energy of mode 98: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].frequency" valueReference="1234" description="natural frequency 99 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].torsional" valueReference="1235" description="fraction of the kinetic energy of mode 99 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].lateral" valueReference="1236" description="fraction of the kinetic energy of mode 99 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].axial" valueReference="1237" description="fraction of the kinetic energy of mode 99 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].tilt" valueReference="1238" description="fraction of the kinetic energy of mode 99 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].mesh_strain" valueReference="1239" description="fraction of the strain energy of mode 99 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].bearing_strain" valueReference="1240" description="fraction of the strain energy of mode 99 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[99].part" valueReference="1241" description="part with the largest share of the kinetic energy of mode 99: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].frequency" valueReference="1242" description="natural frequency 100 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].torsional" valueReference="1243" description="fraction of the kinetic energy of mode 100 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].lateral" valueReference="1244" description="fraction of the kinetic energy of mode 100 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].axial" valueReference="1245" description="fraction of the kinetic energy of mode 100 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].tilt" valueReference="1246" description="fraction of the kinetic energy of mode 100 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].mesh_strain" valueReference="1247" description="fraction of the strain energy of mode 100 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].bearing_strain" valueReference="1248" description="fraction of the strain energy of mode 100 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[100].part" valueReference="1249" description="part with the largest share of the kinetic energy of mode 100: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].frequency" valueReference="1250" description="natural frequency 101 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].torsional" valueReference="1251" description="fraction of the kinetic energy of mode 101 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].lateral" valueReference="1252" description="fraction of the kinetic energy of mode 101 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].axial" valueReference="1253" description="fraction of the kinetic energy of mode 101 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].tilt" valueReference="1254" description="fraction of the kinetic energy of mode 101 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].mesh_strain" valueReference="1255" description="fraction of the strain energy of mode 101 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].bearing_strain" valueReference="1256" description="fraction of the strain energy of mode 101 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[101].part" valueReference="1257" description="part with the largest share of the kinetic energy of mode 101: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].frequency" valueReference="1258" description="natural frequency 102 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].torsional" valueReference="1259" description="fraction of the kinetic energy of mode 102 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].lateral" valueReference="1260" description="fraction of the kinetic energy of mode 102 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].axial" valueReference="1261" description="fraction of the kinetic energy of mode 102 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].tilt" valueReference="1262" description="fraction of the kinetic energy of mode 102 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].mesh_strain" valueReference="1263" description="fraction of the strain energy of mode 102 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].bearing_strain" valueReference="1264" description="fraction of the strain energy of mode 102 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[102].part" valueReference="1265" description="part with the largest share of the kinetic energy of mode 102: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].frequency" valueReference="1266" description="natural frequency 103 of the mean-stiffness system (ascending, rigid-body modes left out)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].torsional" valueReference="1267" description="fraction of the kinetic energy of mode 103 in rotations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].lateral" valueReference="1268" description="fraction of the kinetic energy of mode 103 in lateral (x, y) translations" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].axial" valueReference="1269" description="fraction of the kinetic energy of mode 103 in axial translations and balance beams" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].tilt" valueReference="1270" description="fraction of the kinetic energy of mode 103 in the tilts of bodies" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].mesh_strain" valueReference="1271" description="fraction of the strain energy of mode 103 in the tooth springs (mean stiffness)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].bearing_strain" valueReference="1272" description="fraction of the strain energy of mode 103 in the bearings (the rest is in shafts and beams)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="mode[103].part" valueReference="1273" description="part with the largest share of the kinetic energy of mode 103: 1 = G4, 2 = G7, 3 = G5, 4 = G8, 5 = G6, 6 = G1, 7 = G2, 8 = G11, 9 = S1, 10 = R1, 11 = S2, 12 = R2, 13 = S3, 14 = R3, 15 = P1.planet[1], 16 = P1.planet[2], 17 = P1.planet[3], 18 = P2.planet[1], 19 = P2.planet[2], 20 = P2.planet[3], 21 = P3.planet[1], 22 = P3.planet[2], 23 = P3.planet[3], 24 = engine, 25 = wheels, 26 = H1, 27 = H2, 28 = H3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="G4.base_radius" valueReference="1274" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G7.base_radius" valueReference="1275" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G5.base_radius" valueReference="1276" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G8.base_radius" valueReference="1277" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G6.base_radius" valueReference="1278" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G1.base_radius" valueReference="1279" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G2.base_radius" valueReference="1280" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G11.base_radius" valueReference="1281" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S1.base_radius" valueReference="1282" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R1.base_radius" valueReference="1283" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S2.base_radius" valueReference="1284" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R2.base_radius" valueReference="1285" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="S3.base_radius" valueReference="1286" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="R3.base_radius" valueReference="1287" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].base_radius" valueReference="1288" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].base_radius" valueReference="1289" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].base_radius" valueReference="1290" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].base_radius" valueReference="1291" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].base_radius" valueReference="1292" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].base_radius" valueReference="1293" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].base_radius" valueReference="1294" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].base_radius" valueReference="1295" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].base_radius" valueReference="1296" description="transverse base radius" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.base_helix_angle" valueReference="1297" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G47.contact_ratio" valueReference="1298" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.transverse_contact_ratio" valueReference="1299" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.overlap_ratio" valueReference="1300" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G47.working_pressure_angle" valueReference="1301" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G58.base_helix_angle" valueReference="1302" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G58.contact_ratio" valueReference="1303" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.transverse_contact_ratio" valueReference="1304" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.overlap_ratio" valueReference="1305" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G58.working_pressure_angle" valueReference="1306" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G61.base_helix_angle" valueReference="1307" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G61.contact_ratio" valueReference="1308" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.transverse_contact_ratio" valueReference="1309" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.overlap_ratio" valueReference="1310" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G61.working_pressure_angle" valueReference="1311" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G211.base_helix_angle" valueReference="1312" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G211.contact_ratio" valueReference="1313" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.transverse_contact_ratio" valueReference="1314" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.overlap_ratio" valueReference="1315" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="G211.working_pressure_angle" valueReference="1316" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].base_helix_angle" valueReference="1317" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].contact_ratio" valueReference="1318" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].transverse_contact_ratio" valueReference="1319" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].overlap_ratio" valueReference="1320" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].working_pressure_angle" valueReference="1321" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].base_helix_angle" valueReference="1322" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].contact_ratio" valueReference="1323" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].transverse_contact_ratio" valueReference="1324" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].overlap_ratio" valueReference="1325" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].working_pressure_angle" valueReference="1326" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].base_helix_angle" valueReference="1327" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].contact_ratio" valueReference="1328" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].transverse_contact_ratio" valueReference="1329" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].overlap_ratio" valueReference="1330" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].working_pressure_angle" valueReference="1331" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].base_helix_angle" valueReference="1332" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].contact_ratio" valueReference="1333" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].transverse_contact_ratio" valueReference="1334" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].overlap_ratio" valueReference="1335" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].working_pressure_angle" valueReference="1336" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].base_helix_angle" valueReference="1337" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].contact_ratio" valueReference="1338" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].transverse_contact_ratio" valueReference="1339" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].overlap_ratio" valueReference="1340" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].working_pressure_angle" valueReference="1341" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].base_helix_angle" valueReference="1342" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].contact_ratio" valueReference="1343" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].transverse_contact_ratio" valueReference="1344" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].overlap_ratio" valueReference="1345" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].working_pressure_angle" valueReference="1346" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].base_helix_angle" valueReference="1347" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].contact_ratio" valueReference="1348" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].transverse_contact_ratio" valueReference="1349" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].overlap_ratio" valueReference="1350" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].working_pressure_angle" valueReference="1351" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].base_helix_angle" valueReference="1352" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].contact_ratio" valueReference="1353" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].transverse_contact_ratio" valueReference="1354" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].overlap_ratio" valueReference="1355" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].working_pressure_angle" valueReference="1356" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].base_helix_angle" valueReference="1357" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].contact_ratio" valueReference="1358" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].transverse_contact_ratio" valueReference="1359" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].overlap_ratio" valueReference="1360" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].working_pressure_angle" valueReference="1361" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].base_helix_angle" valueReference="1362" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].contact_ratio" valueReference="1363" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].transverse_contact_ratio" valueReference="1364" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].overlap_ratio" valueReference="1365" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].working_pressure_angle" valueReference="1366" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].base_helix_angle" valueReference="1367" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].contact_ratio" valueReference="1368" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].transverse_contact_ratio" valueReference="1369" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].overlap_ratio" valueReference="1370" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].working_pressure_angle" valueReference="1371" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].base_helix_angle" valueReference="1372" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].contact_ratio" valueReference="1373" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].transverse_contact_ratio" valueReference="1374" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].overlap_ratio" valueReference="1375" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].working_pressure_angle" valueReference="1376" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].base_helix_angle" valueReference="1377" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].contact_ratio" valueReference="1378" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].transverse_contact_ratio" valueReference="1379" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].overlap_ratio" valueReference="1380" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].working_pressure_angle" valueReference="1381" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].base_helix_angle" valueReference="1382" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].contact_ratio" valueReference="1383" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].transverse_contact_ratio" valueReference="1384" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].overlap_ratio" valueReference="1385" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].working_pressure_angle" valueReference="1386" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].base_helix_angle" valueReference="1387" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].contact_ratio" valueReference="1388" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].transverse_contact_ratio" valueReference="1389" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].overlap_ratio" valueReference="1390" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].working_pressure_angle" valueReference="1391" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].base_helix_angle" valueReference="1392" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].contact_ratio" valueReference="1393" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].transverse_contact_ratio" valueReference="1394" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].overlap_ratio" valueReference="1395" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].working_pressure_angle" valueReference="1396" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].base_helix_angle" valueReference="1397" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].contact_ratio" valueReference="1398" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].transverse_contact_ratio" valueReference="1399" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].overlap_ratio" valueReference="1400" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].working_pressure_angle" valueReference="1401" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].base_helix_angle" valueReference="1402" description="helix angle at the base cylinder" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].contact_ratio" valueReference="1403" description="total contact ratio eps_alpha + eps_beta" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].transverse_contact_ratio" valueReference="1404" description="transverse contact ratio eps_alpha" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].overlap_ratio" valueReference="1405" description="overlap ratio eps_beta = b sin(beta) / (pi m_n)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real min="-1e6" max="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].working_pressure_angle" valueReference="1406" description="transverse working pressure angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="G4.teeth" valueReference="1407" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="G4.normal_module" valueReference="1408" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G4.normal_pressure_angle" valueReference="1409" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G4.helix_angle" valueReference="1410" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G4.face_width" valueReference="1411" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G4.profile_shift" valueReference="1412" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.addendum_coefficient" valueReference="1413" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G4.dedendum_coefficient" valueReference="1414" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G4.mass" valueReference="1415" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G4.inertia" valueReference="1416" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G7.teeth" valueReference="1417" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="G7.normal_module" valueReference="1418" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G7.normal_pressure_angle" valueReference="1419" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G7.helix_angle" valueReference="1420" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G7.face_width" valueReference="1421" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G7.profile_shift" valueReference="1422" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G7.addendum_coefficient" valueReference="1423" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G7.dedendum_coefficient" valueReference="1424" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G7.mass" valueReference="1425" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G7.inertia" valueReference="1426" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G5.teeth" valueReference="1427" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="G5.normal_module" valueReference="1428" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G5.normal_pressure_angle" valueReference="1429" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G5.helix_angle" valueReference="1430" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G5.face_width" valueReference="1431" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G5.profile_shift" valueReference="1432" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G5.addendum_coefficient" valueReference="1433" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G5.dedendum_coefficient" valueReference="1434" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G5.mass" valueReference="1435" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G5.inertia" valueReference="1436" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G5.axial_position" valueReference="1437" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.teeth" valueReference="1438" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="60"/>
    </ScalarVariable>
    <ScalarVariable name="G8.normal_module" valueReference="1439" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G8.normal_pressure_angle" valueReference="1440" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G8.helix_angle" valueReference="1441" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G8.face_width" valueReference="1442" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G8.profile_shift" valueReference="1443" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G8.addendum_coefficient" valueReference="1444" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G8.dedendum_coefficient" valueReference="1445" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G8.mass" valueReference="1446" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G8.inertia" valueReference="1447" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G6.teeth" valueReference="1448" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="45"/>
    </ScalarVariable>
    <ScalarVariable name="G6.normal_module" valueReference="1449" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G6.normal_pressure_angle" valueReference="1450" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G6.helix_angle" valueReference="1451" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G6.face_width" valueReference="1452" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G6.profile_shift" valueReference="1453" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G6.addendum_coefficient" valueReference="1454" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G6.dedendum_coefficient" valueReference="1455" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G6.mass" valueReference="1456" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G6.inertia" valueReference="1457" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G6.axial_position" valueReference="1458" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1.teeth" valueReference="1459" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="55"/>
    </ScalarVariable>
    <ScalarVariable name="G1.normal_module" valueReference="1460" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="G1.normal_pressure_angle" valueReference="1461" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G1.helix_angle" valueReference="1462" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="G1.face_width" valueReference="1463" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="G1.profile_shift" valueReference="1464" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1.addendum_coefficient" valueReference="1465" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G1.dedendum_coefficient" valueReference="1466" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G1.mass" valueReference="1467" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G1.inertia" valueReference="1468" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G1.axial_position" valueReference="1469" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.teeth" valueReference="1470" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="23"/>
    </ScalarVariable>
    <ScalarVariable name="G2.normal_module" valueReference="1471" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="G2.normal_pressure_angle" valueReference="1472" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G2.helix_angle" valueReference="1473" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G2.face_width" valueReference="1474" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="G2.profile_shift" valueReference="1475" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.addendum_coefficient" valueReference="1476" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dedendum_coefficient" valueReference="1477" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G2.mass" valueReference="1478" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G2.inertia" valueReference="1479" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="G2.axial_position" valueReference="1480" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11.teeth" valueReference="1481" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="83"/>
    </ScalarVariable>
    <ScalarVariable name="G11.normal_module" valueReference="1482" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="G11.normal_pressure_angle" valueReference="1483" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G11.helix_angle" valueReference="1484" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="G11.face_width" valueReference="1485" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="G11.profile_shift" valueReference="1486" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11.addendum_coefficient" valueReference="1487" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G11.dedendum_coefficient" valueReference="1488" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="G11.mass" valueReference="1489" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="G11.inertia" valueReference="1490" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G11.axial_position" valueReference="1491" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S1.teeth" valueReference="1492" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="S1.normal_module" valueReference="1493" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="S1.normal_pressure_angle" valueReference="1494" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S1.helix_angle" valueReference="1495" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S1.face_width" valueReference="1496" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="S1.profile_shift" valueReference="1497" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S1.addendum_coefficient" valueReference="1498" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="S1.dedendum_coefficient" valueReference="1499" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="S1.mass" valueReference="1500" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="S1.inertia" valueReference="1501" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="R1.teeth" valueReference="1502" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="66"/>
    </ScalarVariable>
    <ScalarVariable name="R1.normal_module" valueReference="1503" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="R1.normal_pressure_angle" valueReference="1504" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R1.helix_angle" valueReference="1505" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R1.face_width" valueReference="1506" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="R1.profile_shift" valueReference="1507" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R1.addendum_coefficient" valueReference="1508" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R1.dedendum_coefficient" valueReference="1509" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="R1.mass" valueReference="1510" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="R1.inertia" valueReference="1511" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.0013"/>
    </ScalarVariable>
    <ScalarVariable name="S2.teeth" valueReference="1512" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="S2.normal_module" valueReference="1513" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="S2.normal_pressure_angle" valueReference="1514" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S2.helix_angle" valueReference="1515" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S2.face_width" valueReference="1516" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="S2.profile_shift" valueReference="1517" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S2.addendum_coefficient" valueReference="1518" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="S2.dedendum_coefficient" valueReference="1519" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="S2.mass" valueReference="1520" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="S2.inertia" valueReference="1521" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="R2.teeth" valueReference="1522" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="66"/>
    </ScalarVariable>
    <ScalarVariable name="R2.normal_module" valueReference="1523" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="R2.normal_pressure_angle" valueReference="1524" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R2.helix_angle" valueReference="1525" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R2.face_width" valueReference="1526" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="R2.profile_shift" valueReference="1527" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R2.addendum_coefficient" valueReference="1528" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R2.dedendum_coefficient" valueReference="1529" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="R2.mass" valueReference="1530" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="R2.inertia" valueReference="1531" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.0013"/>
    </ScalarVariable>
    <ScalarVariable name="S3.teeth" valueReference="1532" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="36"/>
    </ScalarVariable>
    <ScalarVariable name="S3.normal_module" valueReference="1533" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="S3.normal_pressure_angle" valueReference="1534" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S3.helix_angle" valueReference="1535" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="S3.face_width" valueReference="1536" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="S3.profile_shift" valueReference="1537" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S3.addendum_coefficient" valueReference="1538" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="S3.dedendum_coefficient" valueReference="1539" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="S3.mass" valueReference="1540" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="S3.inertia" valueReference="1541" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="R3.teeth" valueReference="1542" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="72"/>
    </ScalarVariable>
    <ScalarVariable name="R3.normal_module" valueReference="1543" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="R3.normal_pressure_angle" valueReference="1544" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R3.helix_angle" valueReference="1545" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="R3.face_width" valueReference="1546" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="R3.profile_shift" valueReference="1547" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R3.addendum_coefficient" valueReference="1548" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="R3.dedendum_coefficient" valueReference="1549" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="R3.mass" valueReference="1550" description="mass of the gear&apos;s body (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="0.44"/>
    </ScalarVariable>
    <ScalarVariable name="R3.inertia" valueReference="1551" description="polar moment of inertia (given in the gear-train file)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.00166"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].teeth" valueReference="1552" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].normal_module" valueReference="1553" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].normal_pressure_angle" valueReference="1554" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].helix_angle" valueReference="1555" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].face_width" valueReference="1556" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].profile_shift" valueReference="1557" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].addendum_coefficient" valueReference="1558" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].dedendum_coefficient" valueReference="1559" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].mass" valueReference="1560" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].inertia" valueReference="1561" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[1].axial_position" valueReference="1562" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].teeth" valueReference="1563" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].normal_module" valueReference="1564" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].normal_pressure_angle" valueReference="1565" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].helix_angle" valueReference="1566" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].face_width" valueReference="1567" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].profile_shift" valueReference="1568" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].addendum_coefficient" valueReference="1569" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].dedendum_coefficient" valueReference="1570" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].mass" valueReference="1571" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].inertia" valueReference="1572" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[2].axial_position" valueReference="1573" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].teeth" valueReference="1574" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].normal_module" valueReference="1575" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].normal_pressure_angle" valueReference="1576" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].helix_angle" valueReference="1577" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].face_width" valueReference="1578" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].profile_shift" valueReference="1579" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].addendum_coefficient" valueReference="1580" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].dedendum_coefficient" valueReference="1581" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].mass" valueReference="1582" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].inertia" valueReference="1583" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P1.planet[3].axial_position" valueReference="1584" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].teeth" valueReference="1585" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].normal_module" valueReference="1586" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].normal_pressure_angle" valueReference="1587" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].helix_angle" valueReference="1588" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].face_width" valueReference="1589" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].profile_shift" valueReference="1590" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].addendum_coefficient" valueReference="1591" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].dedendum_coefficient" valueReference="1592" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].mass" valueReference="1593" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].inertia" valueReference="1594" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[1].axial_position" valueReference="1595" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].teeth" valueReference="1596" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].normal_module" valueReference="1597" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].normal_pressure_angle" valueReference="1598" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].helix_angle" valueReference="1599" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].face_width" valueReference="1600" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].profile_shift" valueReference="1601" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].addendum_coefficient" valueReference="1602" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].dedendum_coefficient" valueReference="1603" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].mass" valueReference="1604" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].inertia" valueReference="1605" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[2].axial_position" valueReference="1606" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].teeth" valueReference="1607" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].normal_module" valueReference="1608" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].normal_pressure_angle" valueReference="1609" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].helix_angle" valueReference="1610" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].face_width" valueReference="1611" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].profile_shift" valueReference="1612" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].addendum_coefficient" valueReference="1613" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].dedendum_coefficient" valueReference="1614" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].mass" valueReference="1615" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].inertia" valueReference="1616" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P2.planet[3].axial_position" valueReference="1617" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].teeth" valueReference="1618" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].normal_module" valueReference="1619" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].normal_pressure_angle" valueReference="1620" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].helix_angle" valueReference="1621" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].face_width" valueReference="1622" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].profile_shift" valueReference="1623" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].addendum_coefficient" valueReference="1624" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].dedendum_coefficient" valueReference="1625" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].mass" valueReference="1626" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].inertia" valueReference="1627" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[1].axial_position" valueReference="1628" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].teeth" valueReference="1629" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].normal_module" valueReference="1630" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].normal_pressure_angle" valueReference="1631" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].helix_angle" valueReference="1632" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].face_width" valueReference="1633" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].profile_shift" valueReference="1634" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].addendum_coefficient" valueReference="1635" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].dedendum_coefficient" valueReference="1636" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].mass" valueReference="1637" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].inertia" valueReference="1638" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[2].axial_position" valueReference="1639" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].teeth" valueReference="1640" description="number of teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="1000000" start="18"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].normal_module" valueReference="1641" description="normal module" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].normal_pressure_angle" valueReference="1642" description="normal pressure angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.08726646259971647" max="0.7853981633974483" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].helix_angle" valueReference="1643" description="reference helix angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.0471975511965976" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].face_width" valueReference="1644" description="face width" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100" start="0.018"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].profile_shift" valueReference="1645" description="profile shift coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.5" max="1.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].addendum_coefficient" valueReference="1646" description="addendum coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].dedendum_coefficient" valueReference="1647" description="basic-rack dedendum h_fP / m_n" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="2" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].mass" valueReference="1648" description="mass of the gear&apos;s body, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg" min="1e-6" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].inertia" valueReference="1649" description="polar moment of inertia, from a steel blank (the gear-train file gives none)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2" min="1e-9" max="1e7"/>
    </ScalarVariable>
    <ScalarVariable name="P3.planet[3].axial_position" valueReference="1650" description="centre of the face width along the body&apos;s axis (the mesh point of a tilting body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.kx" valueReference="1651" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.ky" valueReference="1652" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.kz" valueReference="1653" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.axial_position" valueReference="1654" description="place of the bearing along its body&apos;s axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.k_tilt" valueReference="1655" description="moment stiffness about both transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4.5e5"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.damping_ratio" valueReference="1656" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.drag_torque" valueReference="1657" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.friction_coefficient" valueReference="1658" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G5_bearing.mean_diameter" valueReference="1659" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.kx" valueReference="1660" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.ky" valueReference="1661" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.kz" valueReference="1662" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.axial_position" valueReference="1663" description="place of the bearing along its body&apos;s axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.k_tilt" valueReference="1664" description="moment stiffness about both transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4.5e5"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.damping_ratio" valueReference="1665" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.drag_torque" valueReference="1666" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.friction_coefficient" valueReference="1667" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G6_bearing.mean_diameter" valueReference="1668" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.kx" valueReference="1669" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.ky" valueReference="1670" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.kz" valueReference="1671" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.axial_position" valueReference="1672" description="place of the bearing along its body&apos;s axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.k_tilt" valueReference="1673" description="moment stiffness about both transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4.5e5"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.damping_ratio" valueReference="1674" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.drag_torque" valueReference="1675" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.friction_coefficient" valueReference="1676" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G1_bearing.mean_diameter" valueReference="1677" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.kx" valueReference="1678" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.ky" valueReference="1679" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.kz" valueReference="1680" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.axial_position" valueReference="1681" description="place of the bearing along its body&apos;s axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.k_tilt" valueReference="1682" description="moment stiffness about both transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4.5e5"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.damping_ratio" valueReference="1683" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.drag_torque" valueReference="1684" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.friction_coefficient" valueReference="1685" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G2_bearing.mean_diameter" valueReference="1686" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.kx" valueReference="1687" description="bearing stiffness along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.ky" valueReference="1688" description="bearing stiffness along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.kz" valueReference="1689" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="5e8"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.axial_position" valueReference="1690" description="place of the bearing along its body&apos;s axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.k_tilt" valueReference="1691" description="moment stiffness about both transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2.5e6"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.damping_ratio" valueReference="1692" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.drag_torque" valueReference="1693" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.friction_coefficient" valueReference="1694" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G11_bearing.mean_diameter" valueReference="1695" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.kz" valueReference="1696" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.damping_ratio" valueReference="1697" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.drag_torque" valueReference="1698" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.friction_coefficient" valueReference="1699" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_bearing.mean_diameter" valueReference="1700" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.kz" valueReference="1701" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.damping_ratio" valueReference="1702" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.drag_torque" valueReference="1703" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.friction_coefficient" valueReference="1704" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_bearing.mean_diameter" valueReference="1705" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.kz" valueReference="1706" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.damping_ratio" valueReference="1707" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.drag_torque" valueReference="1708" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.friction_coefficient" valueReference="1709" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_bearing.mean_diameter" valueReference="1710" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.kz" valueReference="1711" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.damping_ratio" valueReference="1712" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.drag_torque" valueReference="1713" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.friction_coefficient" valueReference="1714" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S1_bearing.mean_diameter" valueReference="1715" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.kz" valueReference="1716" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.damping_ratio" valueReference="1717" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.drag_torque" valueReference="1718" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.friction_coefficient" valueReference="1719" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S3_bearing.mean_diameter" valueReference="1720" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.kz" valueReference="1721" description="bearing stiffness along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.damping_ratio" valueReference="1722" description="damping ratio of the bearing springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.drag_torque" valueReference="1723" description="load-independent drag torque against the body&apos;s spin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1e6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.friction_coefficient" valueReference="1724" description="friction coefficient of the load-dependent loss mu_b |F| d_m / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R3_bearing.mean_diameter" valueReference="1725" description="mean diameter d_m of the bearing (of its rolling elements&apos; pitch circle; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_web.k" valueReference="1726" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e6"/>
    </ScalarVariable>
    <ScalarVariable name="R1_G4_web.damping_ratio" valueReference="1727" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_web.k" valueReference="1728" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e6"/>
    </ScalarVariable>
    <ScalarVariable name="S2_G7_web.damping_ratio" valueReference="1729" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_web.k" valueReference="1730" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="5e6"/>
    </ScalarVariable>
    <ScalarVariable name="R2_G8_web.damping_ratio" valueReference="1731" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="G1_S3_spline.k" valueReference="1732" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e6"/>
    </ScalarVariable>
    <ScalarVariable name="G1_S3_spline.damping_ratio" valueReference="1733" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H2_R3.k" valueReference="1734" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e6"/>
    </ScalarVariable>
    <ScalarVariable name="H2_R3.damping_ratio" valueReference="1735" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H3_G2.k" valueReference="1736" description="torsional stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="H3_G2.damping_ratio" valueReference="1737" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C2.k" valueReference="1738" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C2.damping_ratio" valueReference="1739" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C3.k" valueReference="1740" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C3.damping_ratio" valueReference="1741" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C4.k" valueReference="1742" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C4.damping_ratio" valueReference="1743" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="C1.k" valueReference="1744" description="torsional stiffness of the closed clutch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="3e5"/>
    </ScalarVariable>
    <ScalarVariable name="C1.damping_ratio" valueReference="1745" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="B1.k" valueReference="1746" description="torsional stiffness of the closed brake" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e6"/>
    </ScalarVariable>
    <ScalarVariable name="B1.damping_ratio" valueReference="1747" description="damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_k" valueReference="1748" description="radial and tangential stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_kz" valueReference="1749" description="axial stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_k_tilt" valueReference="1750" description="moment stiffness of each planet pin about the planet&apos;s transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.pin_damping_ratio" valueReference="1751" description="damping ratio of the pin springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H1.mass" valueReference="1752" description="mass of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="H1.inertia" valueReference="1753" description="polar moment of inertia of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_k" valueReference="1754" description="radial and tangential stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_kz" valueReference="1755" description="axial stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_k_tilt" valueReference="1756" description="moment stiffness of each planet pin about the planet&apos;s transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.pin_damping_ratio" valueReference="1757" description="damping ratio of the pin springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H2.mass" valueReference="1758" description="mass of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="H2.inertia" valueReference="1759" description="polar moment of inertia of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="2e-3"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_k" valueReference="1760" description="radial and tangential stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="2e8"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_kz" valueReference="1761" description="axial stiffness of each planet pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1" max="1e14" start="1e8"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_k_tilt" valueReference="1762" description="moment stiffness of each planet pin about the planet&apos;s transverse axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="4e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.pin_damping_ratio" valueReference="1763" description="damping ratio of the pin springs" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="H3.mass" valueReference="1764" description="mass of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e7" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="H3.inertia" valueReference="1765" description="polar moment of inertia of the carrier" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="G47.installation_angle" valueReference="1766" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.center_distance" valueReference="1767" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G47.k_mean" valueReference="1768" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G47.k_scale" valueReference="1769" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.ripple_scale" valueReference="1770" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.te_scale" valueReference="1771" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.te_amplitude" valueReference="1772" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.te_phase" valueReference="1773" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.ste_mean" valueReference="1774" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.damping_ratio" valueReference="1775" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G47.backlash" valueReference="1776" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.friction_coefficient" valueReference="1777" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.oil_viscosity" valueReference="1778" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.roughness" valueReference="1779" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G47.lubricant_factor" valueReference="1780" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G47.phase" valueReference="1781" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.installation_angle" valueReference="1782" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.center_distance" valueReference="1783" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G58.k_mean" valueReference="1784" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G58.k_scale" valueReference="1785" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.ripple_scale" valueReference="1786" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.te_scale" valueReference="1787" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.te_amplitude" valueReference="1788" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.te_phase" valueReference="1789" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.ste_mean" valueReference="1790" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.damping_ratio" valueReference="1791" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G58.backlash" valueReference="1792" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.friction_coefficient" valueReference="1793" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.oil_viscosity" valueReference="1794" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.roughness" valueReference="1795" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G58.lubricant_factor" valueReference="1796" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G58.phase" valueReference="1797" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.installation_angle" valueReference="1798" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.center_distance" valueReference="1799" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G61.k_mean" valueReference="1800" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G61.k_scale" valueReference="1801" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.ripple_scale" valueReference="1802" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.te_scale" valueReference="1803" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.te_amplitude" valueReference="1804" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.te_phase" valueReference="1805" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.ste_mean" valueReference="1806" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.damping_ratio" valueReference="1807" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G61.backlash" valueReference="1808" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.friction_coefficient" valueReference="1809" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.oil_viscosity" valueReference="1810" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.roughness" valueReference="1811" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G61.lubricant_factor" valueReference="1812" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G61.phase" valueReference="1813" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.installation_angle" valueReference="1814" description="direction of the centre line from the driving gear to the driven one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="5.235987755982989"/>
    </ScalarVariable>
    <ScalarVariable name="G211.center_distance" valueReference="1815" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="G211.k_mean" valueReference="1816" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="G211.k_scale" valueReference="1817" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.ripple_scale" valueReference="1818" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.te_scale" valueReference="1819" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.te_amplitude" valueReference="1820" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.te_phase" valueReference="1821" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.ste_mean" valueReference="1822" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.damping_ratio" valueReference="1823" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="G211.backlash" valueReference="1824" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.friction_coefficient" valueReference="1825" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.oil_viscosity" valueReference="1826" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.roughness" valueReference="1827" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="G211.lubricant_factor" valueReference="1828" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="G211.phase" valueReference="1829" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].installation_angle" valueReference="1830" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].center_distance" valueReference="1831" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].k_mean" valueReference="1832" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].k_scale" valueReference="1833" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].ripple_scale" valueReference="1834" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].te_scale" valueReference="1835" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].te_amplitude" valueReference="1836" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].te_phase" valueReference="1837" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].ste_mean" valueReference="1838" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].damping_ratio" valueReference="1839" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].backlash" valueReference="1840" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].friction_coefficient" valueReference="1841" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].oil_viscosity" valueReference="1842" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].roughness" valueReference="1843" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].lubricant_factor" valueReference="1844" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[1].phase" valueReference="1845" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].installation_angle" valueReference="1846" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].center_distance" valueReference="1847" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].k_mean" valueReference="1848" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].k_scale" valueReference="1849" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].ripple_scale" valueReference="1850" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].te_scale" valueReference="1851" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].te_amplitude" valueReference="1852" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].te_phase" valueReference="1853" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].ste_mean" valueReference="1854" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].damping_ratio" valueReference="1855" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].backlash" valueReference="1856" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].friction_coefficient" valueReference="1857" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].oil_viscosity" valueReference="1858" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].roughness" valueReference="1859" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].lubricant_factor" valueReference="1860" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[1].phase" valueReference="1861" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].installation_angle" valueReference="1862" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].center_distance" valueReference="1863" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].k_mean" valueReference="1864" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].k_scale" valueReference="1865" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].ripple_scale" valueReference="1866" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].te_scale" valueReference="1867" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].te_amplitude" valueReference="1868" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].te_phase" valueReference="1869" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].ste_mean" valueReference="1870" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].damping_ratio" valueReference="1871" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].backlash" valueReference="1872" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].friction_coefficient" valueReference="1873" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].oil_viscosity" valueReference="1874" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].roughness" valueReference="1875" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].lubricant_factor" valueReference="1876" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[2].phase" valueReference="1877" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].installation_angle" valueReference="1878" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].center_distance" valueReference="1879" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].k_mean" valueReference="1880" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].k_scale" valueReference="1881" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].ripple_scale" valueReference="1882" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].te_scale" valueReference="1883" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].te_amplitude" valueReference="1884" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].te_phase" valueReference="1885" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].ste_mean" valueReference="1886" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].damping_ratio" valueReference="1887" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].backlash" valueReference="1888" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].friction_coefficient" valueReference="1889" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].oil_viscosity" valueReference="1890" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].roughness" valueReference="1891" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].lubricant_factor" valueReference="1892" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[2].phase" valueReference="1893" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].installation_angle" valueReference="1894" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].center_distance" valueReference="1895" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].k_mean" valueReference="1896" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].k_scale" valueReference="1897" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].ripple_scale" valueReference="1898" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].te_scale" valueReference="1899" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].te_amplitude" valueReference="1900" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].te_phase" valueReference="1901" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].ste_mean" valueReference="1902" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].damping_ratio" valueReference="1903" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].backlash" valueReference="1904" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].friction_coefficient" valueReference="1905" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].oil_viscosity" valueReference="1906" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].roughness" valueReference="1907" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].lubricant_factor" valueReference="1908" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.sun_planet[3].phase" valueReference="1909" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].installation_angle" valueReference="1910" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].center_distance" valueReference="1911" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].k_mean" valueReference="1912" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].k_scale" valueReference="1913" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].ripple_scale" valueReference="1914" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].te_scale" valueReference="1915" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].te_amplitude" valueReference="1916" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].te_phase" valueReference="1917" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].ste_mean" valueReference="1918" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].damping_ratio" valueReference="1919" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].backlash" valueReference="1920" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].friction_coefficient" valueReference="1921" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].oil_viscosity" valueReference="1922" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].roughness" valueReference="1923" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].lubricant_factor" valueReference="1924" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P1.ring_planet[3].phase" valueReference="1925" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].installation_angle" valueReference="1926" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].center_distance" valueReference="1927" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].k_mean" valueReference="1928" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].k_scale" valueReference="1929" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].ripple_scale" valueReference="1930" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].te_scale" valueReference="1931" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].te_amplitude" valueReference="1932" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].te_phase" valueReference="1933" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].ste_mean" valueReference="1934" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].damping_ratio" valueReference="1935" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].backlash" valueReference="1936" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].friction_coefficient" valueReference="1937" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].oil_viscosity" valueReference="1938" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].roughness" valueReference="1939" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].lubricant_factor" valueReference="1940" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[1].phase" valueReference="1941" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].installation_angle" valueReference="1942" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].center_distance" valueReference="1943" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].k_mean" valueReference="1944" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].k_scale" valueReference="1945" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].ripple_scale" valueReference="1946" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].te_scale" valueReference="1947" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].te_amplitude" valueReference="1948" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].te_phase" valueReference="1949" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].ste_mean" valueReference="1950" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].damping_ratio" valueReference="1951" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].backlash" valueReference="1952" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].friction_coefficient" valueReference="1953" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].oil_viscosity" valueReference="1954" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].roughness" valueReference="1955" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].lubricant_factor" valueReference="1956" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[1].phase" valueReference="1957" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].installation_angle" valueReference="1958" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].center_distance" valueReference="1959" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].k_mean" valueReference="1960" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].k_scale" valueReference="1961" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].ripple_scale" valueReference="1962" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].te_scale" valueReference="1963" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].te_amplitude" valueReference="1964" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].te_phase" valueReference="1965" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].ste_mean" valueReference="1966" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].damping_ratio" valueReference="1967" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].backlash" valueReference="1968" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].friction_coefficient" valueReference="1969" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].oil_viscosity" valueReference="1970" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].roughness" valueReference="1971" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].lubricant_factor" valueReference="1972" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[2].phase" valueReference="1973" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].installation_angle" valueReference="1974" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].center_distance" valueReference="1975" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].k_mean" valueReference="1976" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].k_scale" valueReference="1977" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].ripple_scale" valueReference="1978" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].te_scale" valueReference="1979" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].te_amplitude" valueReference="1980" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].te_phase" valueReference="1981" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].ste_mean" valueReference="1982" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].damping_ratio" valueReference="1983" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].backlash" valueReference="1984" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].friction_coefficient" valueReference="1985" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].oil_viscosity" valueReference="1986" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].roughness" valueReference="1987" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].lubricant_factor" valueReference="1988" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[2].phase" valueReference="1989" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].installation_angle" valueReference="1990" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].center_distance" valueReference="1991" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].k_mean" valueReference="1992" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].k_scale" valueReference="1993" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].ripple_scale" valueReference="1994" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].te_scale" valueReference="1995" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].te_amplitude" valueReference="1996" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].te_phase" valueReference="1997" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].ste_mean" valueReference="1998" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].damping_ratio" valueReference="1999" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].backlash" valueReference="2000" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].friction_coefficient" valueReference="2001" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].oil_viscosity" valueReference="2002" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].roughness" valueReference="2003" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].lubricant_factor" valueReference="2004" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.sun_planet[3].phase" valueReference="2005" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].installation_angle" valueReference="2006" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].center_distance" valueReference="2007" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].k_mean" valueReference="2008" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].k_scale" valueReference="2009" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].ripple_scale" valueReference="2010" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].te_scale" valueReference="2011" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].te_amplitude" valueReference="2012" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].te_phase" valueReference="2013" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].ste_mean" valueReference="2014" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].damping_ratio" valueReference="2015" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].backlash" valueReference="2016" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].friction_coefficient" valueReference="2017" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].oil_viscosity" valueReference="2018" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].roughness" valueReference="2019" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].lubricant_factor" valueReference="2020" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P2.ring_planet[3].phase" valueReference="2021" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].installation_angle" valueReference="2022" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].center_distance" valueReference="2023" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].k_mean" valueReference="2024" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].k_scale" valueReference="2025" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].ripple_scale" valueReference="2026" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].te_scale" valueReference="2027" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].te_amplitude" valueReference="2028" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].te_phase" valueReference="2029" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].ste_mean" valueReference="2030" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].damping_ratio" valueReference="2031" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].backlash" valueReference="2032" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].friction_coefficient" valueReference="2033" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].oil_viscosity" valueReference="2034" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].roughness" valueReference="2035" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].lubricant_factor" valueReference="2036" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[1].phase" valueReference="2037" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].installation_angle" valueReference="2038" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].center_distance" valueReference="2039" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].k_mean" valueReference="2040" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].k_scale" valueReference="2041" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].ripple_scale" valueReference="2042" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].te_scale" valueReference="2043" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].te_amplitude" valueReference="2044" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].te_phase" valueReference="2045" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].ste_mean" valueReference="2046" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].damping_ratio" valueReference="2047" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].backlash" valueReference="2048" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].friction_coefficient" valueReference="2049" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].oil_viscosity" valueReference="2050" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].roughness" valueReference="2051" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].lubricant_factor" valueReference="2052" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[1].phase" valueReference="2053" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].installation_angle" valueReference="2054" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].center_distance" valueReference="2055" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].k_mean" valueReference="2056" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].k_scale" valueReference="2057" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].ripple_scale" valueReference="2058" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].te_scale" valueReference="2059" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].te_amplitude" valueReference="2060" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].te_phase" valueReference="2061" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].ste_mean" valueReference="2062" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].damping_ratio" valueReference="2063" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].backlash" valueReference="2064" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].friction_coefficient" valueReference="2065" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].oil_viscosity" valueReference="2066" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].roughness" valueReference="2067" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].lubricant_factor" valueReference="2068" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[2].phase" valueReference="2069" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].installation_angle" valueReference="2070" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].center_distance" valueReference="2071" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].k_mean" valueReference="2072" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].k_scale" valueReference="2073" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].ripple_scale" valueReference="2074" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].te_scale" valueReference="2075" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].te_amplitude" valueReference="2076" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].te_phase" valueReference="2077" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].ste_mean" valueReference="2078" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].damping_ratio" valueReference="2079" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].backlash" valueReference="2080" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].friction_coefficient" valueReference="2081" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].oil_viscosity" valueReference="2082" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].roughness" valueReference="2083" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].lubricant_factor" valueReference="2084" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[2].phase" valueReference="2085" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].installation_angle" valueReference="2086" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].center_distance" valueReference="2087" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].k_mean" valueReference="2088" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].k_scale" valueReference="2089" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].ripple_scale" valueReference="2090" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].te_scale" valueReference="2091" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].te_amplitude" valueReference="2092" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].te_phase" valueReference="2093" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].ste_mean" valueReference="2094" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].damping_ratio" valueReference="2095" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].backlash" valueReference="2096" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].friction_coefficient" valueReference="2097" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].oil_viscosity" valueReference="2098" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].roughness" valueReference="2099" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].lubricant_factor" valueReference="2100" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.sun_planet[3].phase" valueReference="2101" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].installation_angle" valueReference="2102" description="direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh&apos;s from its place in its set)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].center_distance" valueReference="2103" description="working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear&apos;s pitch radius; a planet&apos;s, its set&apos;s carrier radius)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm" min="1e-6" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].k_mean" valueReference="2104" description="mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" min="1" max="1e14"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].k_scale" valueReference="2105" description="scale of the whole mesh stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-9" max="1e6" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].ripple_scale" valueReference="2106" description="scale of the stiffness ripple about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].te_scale" valueReference="2107" description="scale of the static-TE variation about its mean" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].te_amplitude" valueReference="2108" description="amplitude of the path error te_amplitude sin(2 pi phi + te_phase)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].te_phase" valueReference="2109" description="phase of the path error (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].ste_mean" valueReference="2110" description="mean static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].damping_ratio" valueReference="2111" description="mesh damping ratio" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].backlash" valueReference="2112" description="clearance between the flanks along the tooth normal (0: always in contact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].friction_coefficient" valueReference="2113" description="constant sliding friction coefficient of the teeth (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].oil_viscosity" valueReference="2114" description="dynamic viscosity of the oil at the contact, for ISO/TR 14179-2&apos;s friction coefficient (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0" max="1e3" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].roughness" valueReference="2115" description="mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2&apos;s friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].lubricant_factor" valueReference="2116" description="lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="P3.ring_planet[3].phase" valueReference="2117" description="mesh phase offset (2 pi = one mesh cycle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1e4" max="1e4" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="engine.shaft_k" valueReference="2118" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="1e4"/>
    </ScalarVariable>
    <ScalarVariable name="engine.shaft_damping_ratio" valueReference="2119" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.inertia" valueReference="2120" description="inertia of the port node" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1e7" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.shaft_k" valueReference="2121" description="torsional stiffness of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="1e-3" max="1e13" start="2e4"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.shaft_damping_ratio" valueReference="2122" description="damping ratio of the port shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="solver.tolerance" valueReference="2123" description="relative tolerance of the error-controlled integrator" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.01" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="2124" description="integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings), 3 ARK4(3)6L implicit-explicit (the mean-stiffness system implicit: for trains whose stiff modes set the step)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="engine.reaction_torque" valueReference="2125" description="torque the train applies through port engine to what drives it, -engine.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of engine)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
    <ScalarVariable name="wheels.shaft_torque" valueReference="2126" description="torque the shaft of torque-driven port wheels applies to the train, in the sense of wheels.torque: the input torque less what the port node&apos;s inertia takes (a motor&apos;s shaft torque)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" min="-1e10" max="1e10"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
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
      <Unknown index="443" dependencies="" dependenciesKind=""/>
      <Unknown index="444" dependencies="" dependenciesKind=""/>
      <Unknown index="445" dependencies="" dependenciesKind=""/>
      <Unknown index="446" dependencies="" dependenciesKind=""/>
      <Unknown index="447" dependencies="" dependenciesKind=""/>
      <Unknown index="448" dependencies="" dependenciesKind=""/>
      <Unknown index="449" dependencies="" dependenciesKind=""/>
      <Unknown index="450" dependencies="" dependenciesKind=""/>
      <Unknown index="2126" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="2127" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="7" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="21" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="22" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="32" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="33" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="44" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="45" dependencies="" dependenciesKind=""/>
      <Unknown index="46" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="" dependenciesKind=""/>
      <Unknown index="48" dependencies="" dependenciesKind=""/>
      <Unknown index="49" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="50" dependencies="" dependenciesKind=""/>
      <Unknown index="51" dependencies="" dependenciesKind=""/>
      <Unknown index="52" dependencies="" dependenciesKind=""/>
      <Unknown index="53" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="54" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="55" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="56" dependencies="" dependenciesKind=""/>
      <Unknown index="57" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="58" dependencies="" dependenciesKind=""/>
      <Unknown index="59" dependencies="" dependenciesKind=""/>
      <Unknown index="60" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="61" dependencies="" dependenciesKind=""/>
      <Unknown index="62" dependencies="" dependenciesKind=""/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="65" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="66" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="67" dependencies="" dependenciesKind=""/>
      <Unknown index="68" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="69" dependencies="" dependenciesKind=""/>
      <Unknown index="70" dependencies="" dependenciesKind=""/>
      <Unknown index="71" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="72" dependencies="" dependenciesKind=""/>
      <Unknown index="73" dependencies="" dependenciesKind=""/>
      <Unknown index="74" dependencies="" dependenciesKind=""/>
      <Unknown index="75" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="76" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="77" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="80" dependencies="" dependenciesKind=""/>
      <Unknown index="81" dependencies="" dependenciesKind=""/>
      <Unknown index="82" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="83" dependencies="" dependenciesKind=""/>
      <Unknown index="84" dependencies="" dependenciesKind=""/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="87" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="88" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="89" dependencies="" dependenciesKind=""/>
      <Unknown index="90" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="91" dependencies="" dependenciesKind=""/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="94" dependencies="" dependenciesKind=""/>
      <Unknown index="95" dependencies="" dependenciesKind=""/>
      <Unknown index="96" dependencies="" dependenciesKind=""/>
      <Unknown index="97" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="98" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="99" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="100" dependencies="" dependenciesKind=""/>
      <Unknown index="101" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="102" dependencies="" dependenciesKind=""/>
      <Unknown index="103" dependencies="" dependenciesKind=""/>
      <Unknown index="104" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="105" dependencies="" dependenciesKind=""/>
      <Unknown index="106" dependencies="" dependenciesKind=""/>
      <Unknown index="107" dependencies="" dependenciesKind=""/>
      <Unknown index="108" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="109" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="110" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="111" dependencies="" dependenciesKind=""/>
      <Unknown index="112" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="113" dependencies="" dependenciesKind=""/>
      <Unknown index="114" dependencies="" dependenciesKind=""/>
      <Unknown index="115" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="116" dependencies="" dependenciesKind=""/>
      <Unknown index="117" dependencies="" dependenciesKind=""/>
      <Unknown index="118" dependencies="" dependenciesKind=""/>
      <Unknown index="119" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="120" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="121" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="122" dependencies="" dependenciesKind=""/>
      <Unknown index="123" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="124" dependencies="" dependenciesKind=""/>
      <Unknown index="125" dependencies="" dependenciesKind=""/>
      <Unknown index="126" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="127" dependencies="" dependenciesKind=""/>
      <Unknown index="128" dependencies="" dependenciesKind=""/>
      <Unknown index="129" dependencies="" dependenciesKind=""/>
      <Unknown index="130" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="131" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="132" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="133" dependencies="" dependenciesKind=""/>
      <Unknown index="134" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="135" dependencies="" dependenciesKind=""/>
      <Unknown index="136" dependencies="" dependenciesKind=""/>
      <Unknown index="137" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="138" dependencies="" dependenciesKind=""/>
      <Unknown index="139" dependencies="" dependenciesKind=""/>
      <Unknown index="140" dependencies="" dependenciesKind=""/>
      <Unknown index="141" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="142" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="143" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="144" dependencies="" dependenciesKind=""/>
      <Unknown index="145" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="146" dependencies="" dependenciesKind=""/>
      <Unknown index="147" dependencies="" dependenciesKind=""/>
      <Unknown index="148" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="149" dependencies="" dependenciesKind=""/>
      <Unknown index="150" dependencies="" dependenciesKind=""/>
      <Unknown index="151" dependencies="" dependenciesKind=""/>
      <Unknown index="152" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="153" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="154" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="155" dependencies="" dependenciesKind=""/>
      <Unknown index="156" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="157" dependencies="" dependenciesKind=""/>
      <Unknown index="158" dependencies="" dependenciesKind=""/>
      <Unknown index="159" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="160" dependencies="" dependenciesKind=""/>
      <Unknown index="161" dependencies="" dependenciesKind=""/>
      <Unknown index="162" dependencies="" dependenciesKind=""/>
      <Unknown index="163" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="164" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="165" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="168" dependencies="" dependenciesKind=""/>
      <Unknown index="169" dependencies="" dependenciesKind=""/>
      <Unknown index="170" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="171" dependencies="" dependenciesKind=""/>
      <Unknown index="172" dependencies="" dependenciesKind=""/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="175" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="176" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="177" dependencies="" dependenciesKind=""/>
      <Unknown index="178" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="179" dependencies="" dependenciesKind=""/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="182" dependencies="" dependenciesKind=""/>
      <Unknown index="183" dependencies="" dependenciesKind=""/>
      <Unknown index="184" dependencies="" dependenciesKind=""/>
      <Unknown index="185" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="186" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="187" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="188" dependencies="" dependenciesKind=""/>
      <Unknown index="189" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="190" dependencies="" dependenciesKind=""/>
      <Unknown index="191" dependencies="" dependenciesKind=""/>
      <Unknown index="192" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="193" dependencies="" dependenciesKind=""/>
      <Unknown index="194" dependencies="" dependenciesKind=""/>
      <Unknown index="195" dependencies="" dependenciesKind=""/>
      <Unknown index="196" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="197" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="198" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="201" dependencies="" dependenciesKind=""/>
      <Unknown index="202" dependencies="" dependenciesKind=""/>
      <Unknown index="203" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="204" dependencies="" dependenciesKind=""/>
      <Unknown index="205" dependencies="" dependenciesKind=""/>
      <Unknown index="206" dependencies="" dependenciesKind=""/>
      <Unknown index="207" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="208" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="209" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="210" dependencies="" dependenciesKind=""/>
      <Unknown index="211" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="212" dependencies="" dependenciesKind=""/>
      <Unknown index="213" dependencies="" dependenciesKind=""/>
      <Unknown index="214" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="215" dependencies="" dependenciesKind=""/>
      <Unknown index="216" dependencies="" dependenciesKind=""/>
      <Unknown index="217" dependencies="" dependenciesKind=""/>
      <Unknown index="218" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="219" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="220" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="221" dependencies="" dependenciesKind=""/>
      <Unknown index="222" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="223" dependencies="" dependenciesKind=""/>
      <Unknown index="224" dependencies="" dependenciesKind=""/>
      <Unknown index="225" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="226" dependencies="" dependenciesKind=""/>
      <Unknown index="227" dependencies="" dependenciesKind=""/>
      <Unknown index="228" dependencies="" dependenciesKind=""/>
      <Unknown index="229" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="230" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="231" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="232" dependencies="" dependenciesKind=""/>
      <Unknown index="233" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="234" dependencies="" dependenciesKind=""/>
      <Unknown index="235" dependencies="" dependenciesKind=""/>
      <Unknown index="236" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="237" dependencies="" dependenciesKind=""/>
      <Unknown index="238" dependencies="" dependenciesKind=""/>
      <Unknown index="239" dependencies="" dependenciesKind=""/>
      <Unknown index="240" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="241" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="242" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="243" dependencies="" dependenciesKind=""/>
      <Unknown index="244" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="245" dependencies="" dependenciesKind=""/>
      <Unknown index="246" dependencies="" dependenciesKind=""/>
      <Unknown index="247" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="248" dependencies="" dependenciesKind=""/>
      <Unknown index="249" dependencies="" dependenciesKind=""/>
      <Unknown index="250" dependencies="" dependenciesKind=""/>
      <Unknown index="251" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="252" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="253" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="254" dependencies="" dependenciesKind=""/>
      <Unknown index="255" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="256" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="257" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="258" dependencies="" dependenciesKind=""/>
      <Unknown index="259" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="260" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="261" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="262" dependencies="" dependenciesKind=""/>
      <Unknown index="263" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="264" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="265" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="266" dependencies="" dependenciesKind=""/>
      <Unknown index="267" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="268" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="269" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="270" dependencies="" dependenciesKind=""/>
      <Unknown index="271" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="272" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="273" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="274" dependencies="" dependenciesKind=""/>
      <Unknown index="275" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="276" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="277" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="278" dependencies="" dependenciesKind=""/>
      <Unknown index="279" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="280" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="281" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="282" dependencies="" dependenciesKind=""/>
      <Unknown index="283" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="284" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="285" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="286" dependencies="" dependenciesKind=""/>
      <Unknown index="287" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="288" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="289" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="290" dependencies="" dependenciesKind=""/>
      <Unknown index="291" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="292" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="293" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="294" dependencies="" dependenciesKind=""/>
      <Unknown index="295" dependencies="" dependenciesKind=""/>
      <Unknown index="296" dependencies="" dependenciesKind=""/>
      <Unknown index="297" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="298" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="299" dependencies="" dependenciesKind=""/>
      <Unknown index="300" dependencies="" dependenciesKind=""/>
      <Unknown index="301" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="302" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="303" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="304" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="305" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="306" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="307" dependencies="" dependenciesKind=""/>
      <Unknown index="308" dependencies="" dependenciesKind=""/>
      <Unknown index="309" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="310" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="311" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="312" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="313" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="314" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="315" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="316" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="317" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="318" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="319" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="320" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="321" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="322" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="323" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="324" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="325" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="326" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="327" dependencies="" dependenciesKind=""/>
      <Unknown index="328" dependencies="" dependenciesKind=""/>
      <Unknown index="329" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="330" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="331" dependencies="" dependenciesKind=""/>
      <Unknown index="332" dependencies="" dependenciesKind=""/>
      <Unknown index="333" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="334" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="335" dependencies="" dependenciesKind=""/>
      <Unknown index="336" dependencies="" dependenciesKind=""/>
      <Unknown index="337" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="338" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="339" dependencies="" dependenciesKind=""/>
      <Unknown index="340" dependencies="" dependenciesKind=""/>
      <Unknown index="341" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="342" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="343" dependencies="" dependenciesKind=""/>
      <Unknown index="344" dependencies="" dependenciesKind=""/>
      <Unknown index="345" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="346" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="347" dependencies="" dependenciesKind=""/>
      <Unknown index="348" dependencies="" dependenciesKind=""/>
      <Unknown index="349" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="350" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="351" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="352" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="353" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="354" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="355" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="356" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="357" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="358" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="359" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="360" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="361" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="362" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="363" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="364" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="365" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="366" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="367" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="368" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="369" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="370" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="371" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="372" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="373" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="374" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="375" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="376" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="377" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="378" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="379" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="380" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="381" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="382" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="383" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="384" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="385" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="386" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="387" dependencies="" dependenciesKind=""/>
      <Unknown index="388" dependencies="" dependenciesKind=""/>
      <Unknown index="389" dependencies="" dependenciesKind=""/>
      <Unknown index="390" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="391" dependencies="" dependenciesKind=""/>
      <Unknown index="392" dependencies="" dependenciesKind=""/>
      <Unknown index="393" dependencies="" dependenciesKind=""/>
      <Unknown index="394" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="395" dependencies="" dependenciesKind=""/>
      <Unknown index="396" dependencies="" dependenciesKind=""/>
      <Unknown index="397" dependencies="" dependenciesKind=""/>
      <Unknown index="398" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="399" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="400" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="401" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="402" dependencies="" dependenciesKind=""/>
      <Unknown index="403" dependencies="" dependenciesKind=""/>
      <Unknown index="404" dependencies="" dependenciesKind=""/>
      <Unknown index="405" dependencies="" dependenciesKind=""/>
      <Unknown index="406" dependencies="" dependenciesKind=""/>
      <Unknown index="407" dependencies="" dependenciesKind=""/>
      <Unknown index="408" dependencies="" dependenciesKind=""/>
      <Unknown index="409" dependencies="" dependenciesKind=""/>
      <Unknown index="410" dependencies="" dependenciesKind=""/>
      <Unknown index="411" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="412" dependencies="" dependenciesKind=""/>
      <Unknown index="413" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="414" dependencies="" dependenciesKind=""/>
      <Unknown index="415" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="416" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="417" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="418" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="419" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="420" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="421" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="422" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="423" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="424" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="425" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="426" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="427" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="428" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="429" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="430" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="431" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="432" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="433" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="434" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="435" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="436" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="437" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="438" dependencies="" dependenciesKind=""/>
      <Unknown index="439" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="440" dependencies="" dependenciesKind=""/>
      <Unknown index="441" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="442" dependencies="" dependenciesKind=""/>
      <Unknown index="443" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="444" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="445" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="446" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="447" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="448" dependencies="" dependenciesKind=""/>
      <Unknown index="449" dependencies="" dependenciesKind=""/>
      <Unknown index="450" dependencies="" dependenciesKind=""/>
      <Unknown index="451" dependencies="" dependenciesKind=""/>
      <Unknown index="452" dependencies="" dependenciesKind=""/>
      <Unknown index="453" dependencies="" dependenciesKind=""/>
      <Unknown index="454" dependencies="" dependenciesKind=""/>
      <Unknown index="455" dependencies="" dependenciesKind=""/>
      <Unknown index="456" dependencies="" dependenciesKind=""/>
      <Unknown index="457" dependencies="" dependenciesKind=""/>
      <Unknown index="458" dependencies="" dependenciesKind=""/>
      <Unknown index="459" dependencies="" dependenciesKind=""/>
      <Unknown index="460" dependencies="" dependenciesKind=""/>
      <Unknown index="461" dependencies="" dependenciesKind=""/>
      <Unknown index="462" dependencies="" dependenciesKind=""/>
      <Unknown index="463" dependencies="" dependenciesKind=""/>
      <Unknown index="464" dependencies="" dependenciesKind=""/>
      <Unknown index="465" dependencies="" dependenciesKind=""/>
      <Unknown index="466" dependencies="" dependenciesKind=""/>
      <Unknown index="467" dependencies="" dependenciesKind=""/>
      <Unknown index="468" dependencies="" dependenciesKind=""/>
      <Unknown index="469" dependencies="" dependenciesKind=""/>
      <Unknown index="470" dependencies="" dependenciesKind=""/>
      <Unknown index="471" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="472" dependencies="" dependenciesKind=""/>
      <Unknown index="473" dependencies="" dependenciesKind=""/>
      <Unknown index="474" dependencies="" dependenciesKind=""/>
      <Unknown index="475" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="476" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="477" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="478" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="479" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="480" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="481" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="482" dependencies="" dependenciesKind=""/>
      <Unknown index="483" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="484" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="485" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="486" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="487" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="488" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="489" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="490" dependencies="" dependenciesKind=""/>
      <Unknown index="491" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="492" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="493" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="494" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="495" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="496" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="497" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="498" dependencies="" dependenciesKind=""/>
      <Unknown index="499" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="500" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="501" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="502" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="503" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="504" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="505" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="506" dependencies="" dependenciesKind=""/>
      <Unknown index="507" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="508" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="509" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="510" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="511" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="512" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="513" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="514" dependencies="" dependenciesKind=""/>
      <Unknown index="515" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="516" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="517" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="518" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="519" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="520" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="521" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="522" dependencies="" dependenciesKind=""/>
      <Unknown index="523" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="524" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="525" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="526" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="527" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="528" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="529" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="530" dependencies="" dependenciesKind=""/>
      <Unknown index="531" dependencies="" dependenciesKind=""/>
      <Unknown index="532" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="533" dependencies="" dependenciesKind=""/>
      <Unknown index="534" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="535" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="536" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="537" dependencies="" dependenciesKind=""/>
      <Unknown index="538" dependencies="" dependenciesKind=""/>
      <Unknown index="539" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="540" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="541" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="542" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="543" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="544" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="545" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="546" dependencies="" dependenciesKind=""/>
      <Unknown index="547" dependencies="" dependenciesKind=""/>
      <Unknown index="548" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="549" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="550" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="551" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="552" dependencies="" dependenciesKind=""/>
      <Unknown index="553" dependencies="" dependenciesKind=""/>
      <Unknown index="554" dependencies="" dependenciesKind=""/>
      <Unknown index="555" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="556" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="557" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="558" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="559" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="560" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="561" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="562" dependencies="" dependenciesKind=""/>
      <Unknown index="563" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="564" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="565" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="566" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="567" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="568" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="569" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="570" dependencies="" dependenciesKind=""/>
      <Unknown index="571" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="572" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="573" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="574" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="575" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="576" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="577" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="578" dependencies="" dependenciesKind=""/>
      <Unknown index="579" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="580" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="581" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="582" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="583" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="584" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="585" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="586" dependencies="" dependenciesKind=""/>
      <Unknown index="587" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="588" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="589" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="590" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="591" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="592" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="593" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="594" dependencies="" dependenciesKind=""/>
      <Unknown index="595" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="596" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="597" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="598" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="599" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="600" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="601" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="602" dependencies="" dependenciesKind=""/>
      <Unknown index="603" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="604" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="605" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="606" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="607" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="608" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="609" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="610" dependencies="" dependenciesKind=""/>
      <Unknown index="611" dependencies="" dependenciesKind=""/>
      <Unknown index="612" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="613" dependencies="" dependenciesKind=""/>
      <Unknown index="614" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="615" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="616" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="617" dependencies="" dependenciesKind=""/>
      <Unknown index="618" dependencies="" dependenciesKind=""/>
      <Unknown index="619" dependencies="" dependenciesKind=""/>
      <Unknown index="620" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="621" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="622" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="623" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="624" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="625" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="626" dependencies="" dependenciesKind=""/>
      <Unknown index="627" dependencies="" dependenciesKind=""/>
      <Unknown index="628" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="629" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="630" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="631" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="632" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="633" dependencies="" dependenciesKind=""/>
      <Unknown index="634" dependencies="" dependenciesKind=""/>
      <Unknown index="635" dependencies="" dependenciesKind=""/>
      <Unknown index="636" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="637" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="638" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="639" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="640" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="641" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="642" dependencies="" dependenciesKind=""/>
      <Unknown index="643" dependencies="" dependenciesKind=""/>
      <Unknown index="644" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="645" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="646" dependencies="" dependenciesKind=""/>
      <Unknown index="647" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="648" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="649" dependencies="" dependenciesKind=""/>
      <Unknown index="650" dependencies="" dependenciesKind=""/>
      <Unknown index="651" dependencies="" dependenciesKind=""/>
      <Unknown index="652" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="653" dependencies="" dependenciesKind=""/>
      <Unknown index="654" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="655" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="656" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="657" dependencies="" dependenciesKind=""/>
      <Unknown index="658" dependencies="" dependenciesKind=""/>
      <Unknown index="659" dependencies="" dependenciesKind=""/>
      <Unknown index="660" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="661" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="662" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="663" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="664" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="665" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="666" dependencies="" dependenciesKind=""/>
      <Unknown index="667" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="668" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="669" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="670" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="671" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="672" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="673" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="674" dependencies="" dependenciesKind=""/>
      <Unknown index="675" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="676" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="677" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="678" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="679" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="680" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="681" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="682" dependencies="" dependenciesKind=""/>
      <Unknown index="683" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="684" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="685" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="686" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="687" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="688" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="689" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="690" dependencies="" dependenciesKind=""/>
      <Unknown index="691" dependencies="" dependenciesKind=""/>
      <Unknown index="692" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="693" dependencies="" dependenciesKind=""/>
      <Unknown index="694" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="695" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="696" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="697" dependencies="" dependenciesKind=""/>
      <Unknown index="698" dependencies="" dependenciesKind=""/>
      <Unknown index="699" dependencies="" dependenciesKind=""/>
      <Unknown index="700" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="701" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="702" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="703" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="704" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="705" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="706" dependencies="" dependenciesKind=""/>
      <Unknown index="707" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="708" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="709" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="710" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="711" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="712" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="713" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="714" dependencies="" dependenciesKind=""/>
      <Unknown index="715" dependencies="" dependenciesKind=""/>
      <Unknown index="716" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="717" dependencies="" dependenciesKind=""/>
      <Unknown index="718" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="719" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="720" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="721" dependencies="" dependenciesKind=""/>
      <Unknown index="722" dependencies="" dependenciesKind=""/>
      <Unknown index="723" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="724" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="725" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="726" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="727" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="728" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="729" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="730" dependencies="" dependenciesKind=""/>
      <Unknown index="731" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="732" dependencies="" dependenciesKind=""/>
      <Unknown index="733" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="734" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="735" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="736" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="737" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="738" dependencies="" dependenciesKind=""/>
      <Unknown index="739" dependencies="" dependenciesKind=""/>
      <Unknown index="740" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="741" dependencies="" dependenciesKind=""/>
      <Unknown index="742" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="743" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="744" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="745" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="746" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="747" dependencies="" dependenciesKind=""/>
      <Unknown index="748" dependencies="" dependenciesKind=""/>
      <Unknown index="749" dependencies="" dependenciesKind=""/>
      <Unknown index="750" dependencies="" dependenciesKind=""/>
      <Unknown index="751" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="752" dependencies="" dependenciesKind=""/>
      <Unknown index="753" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="754" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="755" dependencies="" dependenciesKind=""/>
      <Unknown index="756" dependencies="" dependenciesKind=""/>
      <Unknown index="757" dependencies="" dependenciesKind=""/>
      <Unknown index="758" dependencies="" dependenciesKind=""/>
      <Unknown index="759" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="760" dependencies="" dependenciesKind=""/>
      <Unknown index="761" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="762" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="763" dependencies="" dependenciesKind=""/>
      <Unknown index="764" dependencies="" dependenciesKind=""/>
      <Unknown index="765" dependencies="" dependenciesKind=""/>
      <Unknown index="766" dependencies="" dependenciesKind=""/>
      <Unknown index="767" dependencies="" dependenciesKind=""/>
      <Unknown index="768" dependencies="" dependenciesKind=""/>
      <Unknown index="769" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="770" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="771" dependencies="" dependenciesKind=""/>
      <Unknown index="772" dependencies="" dependenciesKind=""/>
      <Unknown index="773" dependencies="" dependenciesKind=""/>
      <Unknown index="774" dependencies="" dependenciesKind=""/>
      <Unknown index="775" dependencies="" dependenciesKind=""/>
      <Unknown index="776" dependencies="" dependenciesKind=""/>
      <Unknown index="777" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="778" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="779" dependencies="" dependenciesKind=""/>
      <Unknown index="780" dependencies="" dependenciesKind=""/>
      <Unknown index="781" dependencies="" dependenciesKind=""/>
      <Unknown index="782" dependencies="" dependenciesKind=""/>
      <Unknown index="783" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="784" dependencies="" dependenciesKind=""/>
      <Unknown index="785" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="786" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="787" dependencies="" dependenciesKind=""/>
      <Unknown index="788" dependencies="" dependenciesKind=""/>
      <Unknown index="789" dependencies="" dependenciesKind=""/>
      <Unknown index="790" dependencies="" dependenciesKind=""/>
      <Unknown index="791" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="792" dependencies="" dependenciesKind=""/>
      <Unknown index="793" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="794" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="795" dependencies="" dependenciesKind=""/>
      <Unknown index="796" dependencies="" dependenciesKind=""/>
      <Unknown index="797" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="798" dependencies="" dependenciesKind=""/>
      <Unknown index="799" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="800" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="801" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="802" dependencies="" dependenciesKind=""/>
      <Unknown index="803" dependencies="" dependenciesKind=""/>
      <Unknown index="804" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="805" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="806" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="807" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="808" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="809" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="810" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="811" dependencies="" dependenciesKind=""/>
      <Unknown index="812" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="813" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="814" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="815" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="816" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="817" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="818" dependencies="" dependenciesKind=""/>
      <Unknown index="819" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="820" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="821" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="822" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="823" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="824" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="825" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="826" dependencies="" dependenciesKind=""/>
      <Unknown index="827" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="828" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="829" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="830" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="831" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="832" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="833" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="834" dependencies="" dependenciesKind=""/>
      <Unknown index="835" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="836" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="837" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="838" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="839" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="840" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="841" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="842" dependencies="" dependenciesKind=""/>
      <Unknown index="843" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="844" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="845" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="846" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="847" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="848" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="849" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="850" dependencies="" dependenciesKind=""/>
      <Unknown index="851" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="852" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="853" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="854" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="855" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="856" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="857" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="858" dependencies="" dependenciesKind=""/>
      <Unknown index="859" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="860" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="861" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="862" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="863" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="864" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="865" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="866" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="867" dependencies="" dependenciesKind=""/>
      <Unknown index="868" dependencies="" dependenciesKind=""/>
      <Unknown index="869" dependencies="" dependenciesKind=""/>
      <Unknown index="870" dependencies="" dependenciesKind=""/>
      <Unknown index="871" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="872" dependencies="" dependenciesKind=""/>
      <Unknown index="873" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="874" dependencies="" dependenciesKind=""/>
      <Unknown index="875" dependencies="" dependenciesKind=""/>
      <Unknown index="876" dependencies="" dependenciesKind=""/>
      <Unknown index="877" dependencies="" dependenciesKind=""/>
      <Unknown index="878" dependencies="" dependenciesKind=""/>
      <Unknown index="879" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="880" dependencies="" dependenciesKind=""/>
      <Unknown index="881" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="882" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="883" dependencies="" dependenciesKind=""/>
      <Unknown index="884" dependencies="" dependenciesKind=""/>
      <Unknown index="885" dependencies="" dependenciesKind=""/>
      <Unknown index="886" dependencies="" dependenciesKind=""/>
      <Unknown index="887" dependencies="" dependenciesKind=""/>
      <Unknown index="888" dependencies="" dependenciesKind=""/>
      <Unknown index="889" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="890" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="891" dependencies="" dependenciesKind=""/>
      <Unknown index="892" dependencies="" dependenciesKind=""/>
      <Unknown index="893" dependencies="" dependenciesKind=""/>
      <Unknown index="894" dependencies="" dependenciesKind=""/>
      <Unknown index="895" dependencies="" dependenciesKind=""/>
      <Unknown index="896" dependencies="" dependenciesKind=""/>
      <Unknown index="897" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="898" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="899" dependencies="" dependenciesKind=""/>
      <Unknown index="900" dependencies="" dependenciesKind=""/>
      <Unknown index="901" dependencies="" dependenciesKind=""/>
      <Unknown index="902" dependencies="" dependenciesKind=""/>
      <Unknown index="903" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="904" dependencies="" dependenciesKind=""/>
      <Unknown index="905" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="906" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="907" dependencies="" dependenciesKind=""/>
      <Unknown index="908" dependencies="" dependenciesKind=""/>
      <Unknown index="909" dependencies="" dependenciesKind=""/>
      <Unknown index="910" dependencies="" dependenciesKind=""/>
      <Unknown index="911" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="912" dependencies="" dependenciesKind=""/>
      <Unknown index="913" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="914" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="915" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="916" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="917" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="918" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="919" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="920" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="921" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="922" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="923" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="924" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="925" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="926" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="927" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="928" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="929" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="930" dependencies="" dependenciesKind=""/>
      <Unknown index="931" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="932" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="933" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="934" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="935" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="936" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="937" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="938" dependencies="" dependenciesKind=""/>
      <Unknown index="939" dependencies="" dependenciesKind=""/>
      <Unknown index="940" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="941" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="942" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="943" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="944" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="945" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="946" dependencies="" dependenciesKind=""/>
      <Unknown index="947" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="948" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="949" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="950" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="951" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="952" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="953" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="954" dependencies="" dependenciesKind=""/>
      <Unknown index="955" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="956" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="957" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="958" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="959" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="960" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="961" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="962" dependencies="" dependenciesKind=""/>
      <Unknown index="963" dependencies="" dependenciesKind=""/>
      <Unknown index="964" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="965" dependencies="" dependenciesKind=""/>
      <Unknown index="966" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="967" dependencies="" dependenciesKind=""/>
      <Unknown index="968" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="969" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="970" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="971" dependencies="" dependenciesKind=""/>
      <Unknown index="972" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="973" dependencies="" dependenciesKind=""/>
      <Unknown index="974" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="975" dependencies="" dependenciesKind=""/>
      <Unknown index="976" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="977" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="978" dependencies="" dependenciesKind=""/>
      <Unknown index="979" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="980" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="981" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="982" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="983" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="984" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="985" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="986" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="987" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="988" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="989" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="990" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="991" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="992" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="993" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="994" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="995" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="996" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="997" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="998" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="999" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1000" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1001" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1002" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1003" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1004" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1005" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1006" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1007" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1008" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1009" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1010" dependencies="" dependenciesKind=""/>
      <Unknown index="1011" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1012" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1013" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1014" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1015" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1016" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1017" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1018" dependencies="" dependenciesKind=""/>
      <Unknown index="1019" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1020" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1021" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1022" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1023" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1024" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1025" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1026" dependencies="" dependenciesKind=""/>
      <Unknown index="1027" dependencies="" dependenciesKind=""/>
      <Unknown index="1028" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1029" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1030" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1031" dependencies="" dependenciesKind=""/>
      <Unknown index="1032" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1033" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1034" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1035" dependencies="" dependenciesKind=""/>
      <Unknown index="1036" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1037" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1038" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1039" dependencies="" dependenciesKind=""/>
      <Unknown index="1040" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1041" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1042" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1043" dependencies="" dependenciesKind=""/>
      <Unknown index="1044" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1045" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1046" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1047" dependencies="" dependenciesKind=""/>
      <Unknown index="1048" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1049" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1050" dependencies="" dependenciesKind=""/>
      <Unknown index="1051" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1052" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1053" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1054" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1055" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1056" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1057" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1058" dependencies="" dependenciesKind=""/>
      <Unknown index="1059" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1060" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1061" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1062" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1063" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1064" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1065" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1066" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1067" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1068" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1069" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1070" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1071" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1072" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1073" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1074" dependencies="" dependenciesKind=""/>
      <Unknown index="1075" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1076" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1077" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1078" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1079" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1080" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1081" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1082" dependencies="" dependenciesKind=""/>
      <Unknown index="1083" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1084" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1085" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1086" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1087" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1088" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1089" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1090" dependencies="" dependenciesKind=""/>
      <Unknown index="1091" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1092" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1093" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1094" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1095" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1096" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1097" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1098" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1099" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1100" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1101" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1102" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1103" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1104" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1105" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1106" dependencies="" dependenciesKind=""/>
      <Unknown index="1107" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1108" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1109" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1110" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1111" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1112" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1113" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1114" dependencies="" dependenciesKind=""/>
      <Unknown index="1115" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1116" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1117" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1118" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1119" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1120" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1121" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1122" dependencies="" dependenciesKind=""/>
      <Unknown index="1123" dependencies="" dependenciesKind=""/>
      <Unknown index="1124" dependencies="" dependenciesKind=""/>
      <Unknown index="1125" dependencies="" dependenciesKind=""/>
      <Unknown index="1126" dependencies="" dependenciesKind=""/>
      <Unknown index="1127" dependencies="" dependenciesKind=""/>
      <Unknown index="1128" dependencies="" dependenciesKind=""/>
      <Unknown index="1129" dependencies="" dependenciesKind=""/>
      <Unknown index="1130" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1131" dependencies="" dependenciesKind=""/>
      <Unknown index="1132" dependencies="" dependenciesKind=""/>
      <Unknown index="1133" dependencies="" dependenciesKind=""/>
      <Unknown index="1134" dependencies="" dependenciesKind=""/>
      <Unknown index="1135" dependencies="" dependenciesKind=""/>
      <Unknown index="1136" dependencies="" dependenciesKind=""/>
      <Unknown index="1137" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1138" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1139" dependencies="" dependenciesKind=""/>
      <Unknown index="1140" dependencies="" dependenciesKind=""/>
      <Unknown index="1141" dependencies="" dependenciesKind=""/>
      <Unknown index="1142" dependencies="" dependenciesKind=""/>
      <Unknown index="1143" dependencies="" dependenciesKind=""/>
      <Unknown index="1144" dependencies="" dependenciesKind=""/>
      <Unknown index="1145" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1146" dependencies="" dependenciesKind=""/>
      <Unknown index="1147" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1148" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1149" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1150" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1151" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1152" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1153" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1154" dependencies="" dependenciesKind=""/>
      <Unknown index="1155" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1156" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1157" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1158" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1159" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1160" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1161" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1162" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1163" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1164" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1165" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1166" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1167" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1168" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1169" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1170" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1171" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1172" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1173" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1174" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1175" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1176" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1177" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1178" dependencies="" dependenciesKind=""/>
      <Unknown index="1179" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1180" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1181" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1182" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1183" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1184" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1185" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1186" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1187" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1188" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1189" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1190" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1191" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1192" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1193" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1194" dependencies="" dependenciesKind=""/>
      <Unknown index="1195" dependencies="" dependenciesKind=""/>
      <Unknown index="1196" dependencies="" dependenciesKind=""/>
      <Unknown index="1197" dependencies="" dependenciesKind=""/>
      <Unknown index="1198" dependencies="" dependenciesKind=""/>
      <Unknown index="1199" dependencies="" dependenciesKind=""/>
      <Unknown index="1200" dependencies="" dependenciesKind=""/>
      <Unknown index="1201" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1202" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1203" dependencies="" dependenciesKind=""/>
      <Unknown index="1204" dependencies="" dependenciesKind=""/>
      <Unknown index="1205" dependencies="" dependenciesKind=""/>
      <Unknown index="1206" dependencies="" dependenciesKind=""/>
      <Unknown index="1207" dependencies="" dependenciesKind=""/>
      <Unknown index="1208" dependencies="" dependenciesKind=""/>
      <Unknown index="1209" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1210" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1211" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1212" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1213" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1214" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1215" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1216" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1217" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1218" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1219" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1220" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1221" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1222" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1223" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1224" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1225" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1226" dependencies="" dependenciesKind=""/>
      <Unknown index="1227" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1228" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1229" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1230" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1231" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1232" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1233" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1234" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1235" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1236" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1237" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1238" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1239" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1240" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1241" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1242" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1243" dependencies="" dependenciesKind=""/>
      <Unknown index="1244" dependencies="" dependenciesKind=""/>
      <Unknown index="1245" dependencies="" dependenciesKind=""/>
      <Unknown index="1246" dependencies="" dependenciesKind=""/>
      <Unknown index="1247" dependencies="" dependenciesKind=""/>
      <Unknown index="1248" dependencies="" dependenciesKind=""/>
      <Unknown index="1249" dependencies="" dependenciesKind=""/>
      <Unknown index="1250" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1251" dependencies="" dependenciesKind=""/>
      <Unknown index="1252" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1253" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1254" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1255" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1256" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1257" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1258" dependencies="" dependenciesKind=""/>
      <Unknown index="1259" dependencies="" dependenciesKind=""/>
      <Unknown index="1260" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1261" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1262" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1263" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1264" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1265" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1266" dependencies="" dependenciesKind=""/>
      <Unknown index="1267" dependencies="" dependenciesKind=""/>
      <Unknown index="1268" dependencies="" dependenciesKind=""/>
      <Unknown index="1269" dependencies="" dependenciesKind=""/>
      <Unknown index="1270" dependencies="" dependenciesKind=""/>
      <Unknown index="1271" dependencies="" dependenciesKind=""/>
      <Unknown index="1272" dependencies="" dependenciesKind=""/>
      <Unknown index="1273" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="1274" dependencies="" dependenciesKind=""/>
      <Unknown index="1275" dependencies="" dependenciesKind=""/>
      <Unknown index="1276" dependencies="" dependenciesKind=""/>
      <Unknown index="1277" dependencies="" dependenciesKind=""/>
      <Unknown index="1278" dependencies="" dependenciesKind=""/>
      <Unknown index="1279" dependencies="" dependenciesKind=""/>
      <Unknown index="1280" dependencies="" dependenciesKind=""/>
      <Unknown index="1281" dependencies="" dependenciesKind=""/>
      <Unknown index="1282" dependencies="" dependenciesKind=""/>
      <Unknown index="1283" dependencies="" dependenciesKind=""/>
      <Unknown index="1284" dependencies="" dependenciesKind=""/>
      <Unknown index="1285" dependencies="" dependenciesKind=""/>
      <Unknown index="1286" dependencies="" dependenciesKind=""/>
      <Unknown index="1287" dependencies="" dependenciesKind=""/>
      <Unknown index="1288" dependencies="" dependenciesKind=""/>
      <Unknown index="1289" dependencies="" dependenciesKind=""/>
      <Unknown index="1290" dependencies="" dependenciesKind=""/>
      <Unknown index="1291" dependencies="" dependenciesKind=""/>
      <Unknown index="1292" dependencies="" dependenciesKind=""/>
      <Unknown index="1293" dependencies="" dependenciesKind=""/>
      <Unknown index="1294" dependencies="" dependenciesKind=""/>
      <Unknown index="1295" dependencies="" dependenciesKind=""/>
      <Unknown index="1296" dependencies="" dependenciesKind=""/>
      <Unknown index="1297" dependencies="" dependenciesKind=""/>
      <Unknown index="1298" dependencies="" dependenciesKind=""/>
      <Unknown index="1299" dependencies="" dependenciesKind=""/>
      <Unknown index="1300" dependencies="" dependenciesKind=""/>
      <Unknown index="1301" dependencies="" dependenciesKind=""/>
      <Unknown index="1302" dependencies="" dependenciesKind=""/>
      <Unknown index="1303" dependencies="" dependenciesKind=""/>
      <Unknown index="1304" dependencies="" dependenciesKind=""/>
      <Unknown index="1305" dependencies="" dependenciesKind=""/>
      <Unknown index="1306" dependencies="" dependenciesKind=""/>
      <Unknown index="1307" dependencies="" dependenciesKind=""/>
      <Unknown index="1308" dependencies="" dependenciesKind=""/>
      <Unknown index="1309" dependencies="" dependenciesKind=""/>
      <Unknown index="1310" dependencies="" dependenciesKind=""/>
      <Unknown index="1311" dependencies="" dependenciesKind=""/>
      <Unknown index="1312" dependencies="" dependenciesKind=""/>
      <Unknown index="1313" dependencies="" dependenciesKind=""/>
      <Unknown index="1314" dependencies="" dependenciesKind=""/>
      <Unknown index="1315" dependencies="" dependenciesKind=""/>
      <Unknown index="1316" dependencies="" dependenciesKind=""/>
      <Unknown index="1317" dependencies="" dependenciesKind=""/>
      <Unknown index="1318" dependencies="" dependenciesKind=""/>
      <Unknown index="1319" dependencies="" dependenciesKind=""/>
      <Unknown index="1320" dependencies="" dependenciesKind=""/>
      <Unknown index="1321" dependencies="" dependenciesKind=""/>
      <Unknown index="1322" dependencies="" dependenciesKind=""/>
      <Unknown index="1323" dependencies="" dependenciesKind=""/>
      <Unknown index="1324" dependencies="" dependenciesKind=""/>
      <Unknown index="1325" dependencies="" dependenciesKind=""/>
      <Unknown index="1326" dependencies="" dependenciesKind=""/>
      <Unknown index="1327" dependencies="" dependenciesKind=""/>
      <Unknown index="1328" dependencies="" dependenciesKind=""/>
      <Unknown index="1329" dependencies="" dependenciesKind=""/>
      <Unknown index="1330" dependencies="" dependenciesKind=""/>
      <Unknown index="1331" dependencies="" dependenciesKind=""/>
      <Unknown index="1332" dependencies="" dependenciesKind=""/>
      <Unknown index="1333" dependencies="" dependenciesKind=""/>
      <Unknown index="1334" dependencies="" dependenciesKind=""/>
      <Unknown index="1335" dependencies="" dependenciesKind=""/>
      <Unknown index="1336" dependencies="" dependenciesKind=""/>
      <Unknown index="1337" dependencies="" dependenciesKind=""/>
      <Unknown index="1338" dependencies="" dependenciesKind=""/>
      <Unknown index="1339" dependencies="" dependenciesKind=""/>
      <Unknown index="1340" dependencies="" dependenciesKind=""/>
      <Unknown index="1341" dependencies="" dependenciesKind=""/>
      <Unknown index="1342" dependencies="" dependenciesKind=""/>
      <Unknown index="1343" dependencies="" dependenciesKind=""/>
      <Unknown index="1344" dependencies="" dependenciesKind=""/>
      <Unknown index="1345" dependencies="" dependenciesKind=""/>
      <Unknown index="1346" dependencies="" dependenciesKind=""/>
      <Unknown index="1347" dependencies="" dependenciesKind=""/>
      <Unknown index="1348" dependencies="" dependenciesKind=""/>
      <Unknown index="1349" dependencies="" dependenciesKind=""/>
      <Unknown index="1350" dependencies="" dependenciesKind=""/>
      <Unknown index="1351" dependencies="" dependenciesKind=""/>
      <Unknown index="1352" dependencies="" dependenciesKind=""/>
      <Unknown index="1353" dependencies="" dependenciesKind=""/>
      <Unknown index="1354" dependencies="" dependenciesKind=""/>
      <Unknown index="1355" dependencies="" dependenciesKind=""/>
      <Unknown index="1356" dependencies="" dependenciesKind=""/>
      <Unknown index="1357" dependencies="" dependenciesKind=""/>
      <Unknown index="1358" dependencies="" dependenciesKind=""/>
      <Unknown index="1359" dependencies="" dependenciesKind=""/>
      <Unknown index="1360" dependencies="" dependenciesKind=""/>
      <Unknown index="1361" dependencies="" dependenciesKind=""/>
      <Unknown index="1362" dependencies="" dependenciesKind=""/>
      <Unknown index="1363" dependencies="" dependenciesKind=""/>
      <Unknown index="1364" dependencies="" dependenciesKind=""/>
      <Unknown index="1365" dependencies="" dependenciesKind=""/>
      <Unknown index="1366" dependencies="" dependenciesKind=""/>
      <Unknown index="1367" dependencies="" dependenciesKind=""/>
      <Unknown index="1368" dependencies="" dependenciesKind=""/>
      <Unknown index="1369" dependencies="" dependenciesKind=""/>
      <Unknown index="1370" dependencies="" dependenciesKind=""/>
      <Unknown index="1371" dependencies="" dependenciesKind=""/>
      <Unknown index="1372" dependencies="" dependenciesKind=""/>
      <Unknown index="1373" dependencies="" dependenciesKind=""/>
      <Unknown index="1374" dependencies="" dependenciesKind=""/>
      <Unknown index="1375" dependencies="" dependenciesKind=""/>
      <Unknown index="1376" dependencies="" dependenciesKind=""/>
      <Unknown index="1377" dependencies="" dependenciesKind=""/>
      <Unknown index="1378" dependencies="" dependenciesKind=""/>
      <Unknown index="1379" dependencies="" dependenciesKind=""/>
      <Unknown index="1380" dependencies="" dependenciesKind=""/>
      <Unknown index="1381" dependencies="" dependenciesKind=""/>
      <Unknown index="1382" dependencies="" dependenciesKind=""/>
      <Unknown index="1383" dependencies="" dependenciesKind=""/>
      <Unknown index="1384" dependencies="" dependenciesKind=""/>
      <Unknown index="1385" dependencies="" dependenciesKind=""/>
      <Unknown index="1386" dependencies="" dependenciesKind=""/>
      <Unknown index="1387" dependencies="" dependenciesKind=""/>
      <Unknown index="1388" dependencies="" dependenciesKind=""/>
      <Unknown index="1389" dependencies="" dependenciesKind=""/>
      <Unknown index="1390" dependencies="" dependenciesKind=""/>
      <Unknown index="1391" dependencies="" dependenciesKind=""/>
      <Unknown index="1392" dependencies="" dependenciesKind=""/>
      <Unknown index="1393" dependencies="" dependenciesKind=""/>
      <Unknown index="1394" dependencies="" dependenciesKind=""/>
      <Unknown index="1395" dependencies="" dependenciesKind=""/>
      <Unknown index="1396" dependencies="" dependenciesKind=""/>
      <Unknown index="1397" dependencies="" dependenciesKind=""/>
      <Unknown index="1398" dependencies="" dependenciesKind=""/>
      <Unknown index="1399" dependencies="" dependenciesKind=""/>
      <Unknown index="1400" dependencies="" dependenciesKind=""/>
      <Unknown index="1401" dependencies="" dependenciesKind=""/>
      <Unknown index="1402" dependencies="" dependenciesKind=""/>
      <Unknown index="1403" dependencies="" dependenciesKind=""/>
      <Unknown index="1404" dependencies="" dependenciesKind=""/>
      <Unknown index="1405" dependencies="" dependenciesKind=""/>
      <Unknown index="1406" dependencies="" dependenciesKind=""/>
      <Unknown index="1407" dependencies="" dependenciesKind=""/>
      <Unknown index="1416" dependencies="" dependenciesKind=""/>
      <Unknown index="1417" dependencies="" dependenciesKind=""/>
      <Unknown index="1426" dependencies="" dependenciesKind=""/>
      <Unknown index="1427" dependencies="" dependenciesKind=""/>
      <Unknown index="1436" dependencies="" dependenciesKind=""/>
      <Unknown index="1437" dependencies="" dependenciesKind=""/>
      <Unknown index="1447" dependencies="" dependenciesKind=""/>
      <Unknown index="1448" dependencies="" dependenciesKind=""/>
      <Unknown index="1457" dependencies="" dependenciesKind=""/>
      <Unknown index="1458" dependencies="" dependenciesKind=""/>
      <Unknown index="1468" dependencies="" dependenciesKind=""/>
      <Unknown index="1469" dependencies="" dependenciesKind=""/>
      <Unknown index="1479" dependencies="" dependenciesKind=""/>
      <Unknown index="1480" dependencies="" dependenciesKind=""/>
      <Unknown index="1501" dependencies="" dependenciesKind=""/>
      <Unknown index="1502" dependencies="" dependenciesKind=""/>
      <Unknown index="1521" dependencies="" dependenciesKind=""/>
      <Unknown index="1522" dependencies="" dependenciesKind=""/>
      <Unknown index="1541" dependencies="" dependenciesKind=""/>
      <Unknown index="1542" dependencies="" dependenciesKind=""/>
      <Unknown index="1561" dependencies="" dependenciesKind=""/>
      <Unknown index="1562" dependencies="" dependenciesKind=""/>
      <Unknown index="1572" dependencies="" dependenciesKind=""/>
      <Unknown index="1573" dependencies="" dependenciesKind=""/>
      <Unknown index="1583" dependencies="" dependenciesKind=""/>
      <Unknown index="1584" dependencies="" dependenciesKind=""/>
      <Unknown index="1594" dependencies="" dependenciesKind=""/>
      <Unknown index="1595" dependencies="" dependenciesKind=""/>
      <Unknown index="1605" dependencies="" dependenciesKind=""/>
      <Unknown index="1606" dependencies="" dependenciesKind=""/>
      <Unknown index="1616" dependencies="" dependenciesKind=""/>
      <Unknown index="1617" dependencies="" dependenciesKind=""/>
      <Unknown index="1627" dependencies="" dependenciesKind=""/>
      <Unknown index="1628" dependencies="" dependenciesKind=""/>
      <Unknown index="1638" dependencies="" dependenciesKind=""/>
      <Unknown index="1639" dependencies="" dependenciesKind=""/>
      <Unknown index="1649" dependencies="" dependenciesKind=""/>
      <Unknown index="1650" dependencies="" dependenciesKind=""/>
      <Unknown index="1768" dependencies="" dependenciesKind=""/>
      <Unknown index="1769" dependencies="" dependenciesKind=""/>
      <Unknown index="1784" dependencies="" dependenciesKind=""/>
      <Unknown index="1785" dependencies="" dependenciesKind=""/>
      <Unknown index="1800" dependencies="" dependenciesKind=""/>
      <Unknown index="1801" dependencies="" dependenciesKind=""/>
      <Unknown index="1816" dependencies="" dependenciesKind=""/>
      <Unknown index="1817" dependencies="" dependenciesKind=""/>
      <Unknown index="1831" dependencies="" dependenciesKind=""/>
      <Unknown index="1832" dependencies="" dependenciesKind=""/>
      <Unknown index="1833" dependencies="" dependenciesKind=""/>
      <Unknown index="1847" dependencies="" dependenciesKind=""/>
      <Unknown index="1848" dependencies="" dependenciesKind=""/>
      <Unknown index="1849" dependencies="" dependenciesKind=""/>
      <Unknown index="1863" dependencies="" dependenciesKind=""/>
      <Unknown index="1864" dependencies="" dependenciesKind=""/>
      <Unknown index="1865" dependencies="" dependenciesKind=""/>
      <Unknown index="1879" dependencies="" dependenciesKind=""/>
      <Unknown index="1880" dependencies="" dependenciesKind=""/>
      <Unknown index="1881" dependencies="" dependenciesKind=""/>
      <Unknown index="1895" dependencies="" dependenciesKind=""/>
      <Unknown index="1896" dependencies="" dependenciesKind=""/>
      <Unknown index="1897" dependencies="" dependenciesKind=""/>
      <Unknown index="1911" dependencies="" dependenciesKind=""/>
      <Unknown index="1912" dependencies="" dependenciesKind=""/>
      <Unknown index="1913" dependencies="" dependenciesKind=""/>
      <Unknown index="1927" dependencies="" dependenciesKind=""/>
      <Unknown index="1928" dependencies="" dependenciesKind=""/>
      <Unknown index="1929" dependencies="" dependenciesKind=""/>
      <Unknown index="1943" dependencies="" dependenciesKind=""/>
      <Unknown index="1944" dependencies="" dependenciesKind=""/>
      <Unknown index="1945" dependencies="" dependenciesKind=""/>
      <Unknown index="1959" dependencies="" dependenciesKind=""/>
      <Unknown index="1960" dependencies="" dependenciesKind=""/>
      <Unknown index="1961" dependencies="" dependenciesKind=""/>
      <Unknown index="1975" dependencies="" dependenciesKind=""/>
      <Unknown index="1976" dependencies="" dependenciesKind=""/>
      <Unknown index="1977" dependencies="" dependenciesKind=""/>
      <Unknown index="1991" dependencies="" dependenciesKind=""/>
      <Unknown index="1992" dependencies="" dependenciesKind=""/>
      <Unknown index="1993" dependencies="" dependenciesKind=""/>
      <Unknown index="2007" dependencies="" dependenciesKind=""/>
      <Unknown index="2008" dependencies="" dependenciesKind=""/>
      <Unknown index="2009" dependencies="" dependenciesKind=""/>
      <Unknown index="2023" dependencies="" dependenciesKind=""/>
      <Unknown index="2024" dependencies="" dependenciesKind=""/>
      <Unknown index="2025" dependencies="" dependenciesKind=""/>
      <Unknown index="2039" dependencies="" dependenciesKind=""/>
      <Unknown index="2040" dependencies="" dependenciesKind=""/>
      <Unknown index="2041" dependencies="" dependenciesKind=""/>
      <Unknown index="2055" dependencies="" dependenciesKind=""/>
      <Unknown index="2056" dependencies="" dependenciesKind=""/>
      <Unknown index="2057" dependencies="" dependenciesKind=""/>
      <Unknown index="2071" dependencies="" dependenciesKind=""/>
      <Unknown index="2072" dependencies="" dependenciesKind=""/>
      <Unknown index="2073" dependencies="" dependenciesKind=""/>
      <Unknown index="2087" dependencies="" dependenciesKind=""/>
      <Unknown index="2088" dependencies="" dependenciesKind=""/>
      <Unknown index="2089" dependencies="" dependenciesKind=""/>
      <Unknown index="2103" dependencies="" dependenciesKind=""/>
      <Unknown index="2104" dependencies="" dependenciesKind=""/>
      <Unknown index="2105" dependencies="" dependenciesKind=""/>
      <Unknown index="2126" dependencies="1 5" dependenciesKind="dependent dependent"/>
      <Unknown index="2127" dependencies="5" dependenciesKind="dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="kingpin" guid="{51dcb3e9-e877-9735-36a7-8789bd950028}" description="Vehicle handling model (seed paper Appendix 4: linear 3-DOF yaw-roll) with Renault Logan I defaults" author="kingpin developers" version="0.1.0" generationTool="kingpin 0.1.0" generationDateAndTime="2026-12-13T10:41:12Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="kingpin" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/rad">
      <BaseUnit kg="1" m="1" s="-2" rad="-1"/>
      <DisplayUnit name="N/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
      <DisplayUnit name="N.m/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="rad.s2/m">
      <BaseUnit m="-1" s="2" rad="1"/>
      <DisplayUnit name="deg/g" factor="561.8796561619687"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Manoeuvre">
      <Enumeration>
        <Item name="external" value="1" description="Steering-wheel angle from the input steering.wheel_angle"/>
        <Item name="step_steer" value="2" description="Ramp to manoeuvre.step.amplitude at manoeuvre.step.rate from manoeuvre.step.start_time"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Time events and state changes of the FMU"/>
    <Category name="logStatusWarning" description="Messages that come with fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages that come with fmi2Discard"/>
    <Category name="logStatusError" description="Messages that come with fmi2Error"/>
    <Category name="logStatusFatal" description="Messages that come with fmi2Fatal"/>
    <Category name="logAll" description="Every call of the FMI API and its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" tolerance="0.000001" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_angle" valueReference="1" description="Steering-wheel angle input (manoeuvre = external); positive turns left" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="2" description="Constant forward speed u" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="22.22222222222222" min="1" max="70"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.mass" valueReference="3" description="Total mass m [estimated: curb 1090-1165 kg plus driver and kit, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1250" min="300" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.sprung_mass" valueReference="4" description="Sprung mass m_s [estimated: test mass less ~35 kg unsprung per corner, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1110" min="200" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelbase" valueReference="5" description="Wheelbase L [published: saloon wheelbase 2630 mm, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.63" min="1.5" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cg_to_front_axle" valueReference="6" description="CG to front axle a [estimated: 61 % front static load, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.026" min="0.3" max="4"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.roll_arm" valueReference="7" description="Sprung CG height above the roll axis h [estimated: vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.45" min="0" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.yaw_inertia" valueReference="8" description="Yaw moment of inertia I_z [estimated: about m·a·b, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2000" min="100" max="20000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.roll_inertia" valueReference="9" description="Sprung roll inertia about its CG I_xs [estimated: vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="400" min="10" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.roll_yaw_product" valueReference="10" description="Roll-yaw product of inertia I_xz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.track_front" valueReference="11" description="Front track [published: 14-inch wheels, DESIGN §3.5 / vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.466" min="0.8" max="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.track_rear" valueReference="12" description="Rear track [published: 14-inch wheels, DESIGN §3.5 / vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.456" min="0.8" max="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.wheel_rate" valueReference="13" description="Front vertical wheel rate per wheel [estimated: 1.3 Hz front ride frequency, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="25600" min="1000" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.wheel_rate" valueReference="14" description="Rear vertical wheel rate per wheel [estimated: 1.5 Hz rear ride frequency, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="21000" min="1000" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.damping" valueReference="15" description="Front damping per wheel, at the wheel [estimated: damping ratio 0.3 on the front quarter, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1770" min="0" max="50000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.damping" valueReference="16" description="Rear damping per wheel, at the wheel [estimated: damping ratio 0.3 on the rear quarter, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1280" min="0" max="50000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.anti_roll_bar" valueReference="17" description="Front anti-roll bar roll stiffness [estimated: 24.5 mm bar (published diameter), stiffness estimated]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="12000" min="0" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.anti_roll_bar" valueReference="18" description="Rear anti-roll bar roll stiffness [estimated: twist-beam roll stiffness folded into the rear wheel rate]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0" min="0" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.front.cornering_stiffness" valueReference="19" description="Front axle cornering stiffness C_af (both tyres) [estimated: effective axle value incl. compliance, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="90000" min="1000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rear.cornering_stiffness" valueReference="20" description="Rear axle cornering stiffness C_ar (both tyres) [estimated: effective axle value incl. compliance, vehicle-notes §2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="95000" min="1000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.roll_steer" valueReference="21" description="Front roll steer C_dphi_f (road-wheel angle per roll angle; seed eq 46)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.roll_steer" valueReference="22" description="Rear roll steer C_dphi_r" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.roll_rate_slip" valueReference="23" description="Front roll-rate slip coefficient C_beta_f (seed eq 46)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.roll_rate_slip" valueReference="24" description="Rear roll-rate slip coefficient C_beta_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.front.camber_thrust" valueReference="25" description="Front camber thrust per roll angle C_phi_f (seed eq 46)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="0" min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rear.camber_thrust" valueReference="26" description="Rear camber thrust per roll angle C_phi_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" start="0" min="-1000000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.front.overturning_coefficient" valueReference="27" description="Front tyre overturning moment per lateral force C_Tf (seed eq 49)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rear.overturning_coefficient" valueReference="28" description="Rear tyre overturning moment per lateral force C_Tr" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="steering.ratio" valueReference="29" description="Overall steering ratio (steering-wheel angle / road-wheel angle) [estimated: 16-18:1 rack and pinion, DESIGN §3.5]" causality="parameter" variability="tunable" initial="exact">
      <Real start="17" min="5" max="40"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.step.amplitude" valueReference="30" description="Step steer: final steering-wheel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988" min="-12.566370614359172" max="12.566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.step.start_time" valueReference="31" description="Step steer: time the ramp starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1" min="0" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.step.rate" valueReference="32" description="Step steer: steering-wheel ramp rate (ISO 7401: 200-500 deg/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="6.981317007977318" min="0.017453292519943295" max="87.26646259971648"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="33" description="Fixed internal integration step (RK4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0.00001" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="handling.yaw_rate" valueReference="34" description="Yaw rate r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="handling.lateral_acceleration" valueReference="35" description="Lateral acceleration of the CG a_y = dv/dt + u r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="handling.lateral_velocity" valueReference="36" description="Lateral velocity of the CG v" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="handling.sideslip" valueReference="37" description="Sideslip angle at the CG beta = atan(v/u)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="handling.roll_angle" valueReference="38" description="Body roll angle phi (positive: right side down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="handling.roll_rate" valueReference="39" description="Body roll rate p" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="steering.road_wheel_angle" valueReference="40" description="Road-wheel angle delta = steering-wheel angle / ratio" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_angle_applied" valueReference="41" description="Steering-wheel angle the manoeuvre applied" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="handling.understeer_gradient" valueReference="42" description="Understeer gradient K = m b/(L C_af) - m a/(L C_ar) (road wheel)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s2/m"/>
    </ScalarVariable>
    <ScalarVariable name="handling.roll_stiffness" valueReference="43" description="Total roll stiffness K_phi = t_f^2 k_f/2 + t_r^2 k_r/2 + bars" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre" valueReference="0" description="Which manoeuvre drives the steering" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Manoeuvre" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

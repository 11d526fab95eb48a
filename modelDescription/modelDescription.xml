<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="kingpin" guid="{c1238fdd-37fa-51c4-ef56-21ba0e544530}" description="Coupled Macpherson suspension, steering-axis, ride and handling vehicle model (Renault Logan I defaults)" author="kingpin developers" version="0.1.0" generationTool="kingpin 0.1.0" generationDateAndTime="2026-12-25T10:11:58Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="kingpin" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
      <DisplayUnit name="N/mm" factor="0.001"/>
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
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="rad.s2/m">
      <BaseUnit m="-1" s="2" rad="1"/>
      <DisplayUnit name="deg/g" factor="561.8796561619687"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
      <DisplayUnit name="mm/rev" factor="6283.185307179586"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
      <DisplayUnit name="deg/mm" factor="0.057295779513082325"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Manoeuvre">
      <Enumeration>
        <Item name="external" value="1" description="Steering from the input steering.wheel_angle (or steering.torque); speed from vehicle.speed; default stop time 10 s"/>
        <Item name="iso4138_constant_radius" value="2" description="ISO 4138 constant radius: preview driver on a left circle of manoeuvre.radius, slow speed ramp; default stop time 90 s"/>
        <Item name="iso4138_constant_steer" value="3" description="ISO 4138 constant steering-wheel angle, slow speed ramp; default stop time 80 s"/>
        <Item name="iso7401_step" value="4" description="ISO 7401 step steer at vehicle.speed (t0 at 50 % of the ramp); default stop time 6 s"/>
        <Item name="iso7401_sine" value="5" description="ISO 7401 one period of a sine at manoeuvre.sine_frequency; default stop time 5 s"/>
        <Item name="iso3888_1_double_lane_change" value="6" description="ISO 3888-1 double lane change with the preview driver; cones counted; default stop time 9 s"/>
        <Item name="steering_release" value="7" description="Returnability: hold manoeuvre.release_angle at low speed, release at manoeuvre.release_time; default stop time 8 s"/>
        <Item name="straight_rough_road" value="8" description="Straight ahead on the ISO 8608 road of road.class; default stop time 10 s"/>
        <Item name="straight_pull" value="9" description="Straight pull: constant vehicle.speed (its start value), the wheel held straight until manoeuvre.release_time, then hands off; holding torque and the drift over the next 100 m; default stop time 9 s"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SteeringControl">
      <Enumeration>
        <Item name="angle" value="1" description="The steering-wheel angle is imposed"/>
        <Item name="torque" value="2" description="The driver torque steering.torque acts on the column (inertia, damping, friction)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadProfile">
      <Enumeration>
        <Item name="smooth" value="1" description="Flat road"/>
        <Item name="iso8608" value="2" description="ISO 8608 random road of class road.class, seed road.seed; left and right tracks coherent in their long waves, rear wheels on the front tracks"/>
        <Item name="external" value="3" description="Heights from the inputs road.z_fl ... road.z_rr"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RoadClass">
      <Enumeration>
        <Item name="A" value="1" description="Gd(n0) = 16e-6 m3"/>
        <Item name="B" value="2" description="Gd(n0) = 64e-6 m3"/>
        <Item name="C" value="3" description="Gd(n0) = 256e-6 m3"/>
        <Item name="D" value="4" description="Gd(n0) = 1024e-6 m3"/>
        <Item name="E" value="5" description="Gd(n0) = 4096e-6 m3"/>
        <Item name="F" value="6" description="Gd(n0) = 16384e-6 m3"/>
        <Item name="G" value="7" description="Gd(n0) = 65536e-6 m3"/>
        <Item name="H" value="8" description="Gd(n0) = 262144e-6 m3"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Solver">
      <Enumeration>
        <Item name="dopri5" value="1" description="Dormand-Prince 5(4) with error control at the experiment's tolerance, steps up to solver.max_step"/>
        <Item name="rk4" value="2" description="Classical Runge-Kutta at the fixed step solver.step"/>
        <Item name="tsit5" value="3" description="Tsitouras 5(4) with error control at the experiment's tolerance, steps up to solver.max_step (fewer steps than dopri5 at a tolerance)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Joints">
      <Enumeration>
        <Item name="compliant" value="1" description="The arm bushings, top mounts and rack mount at their rates: compliance steer and camber under the tyres' loads"/>
        <Item name="rigid" value="2" description="Every front joint rigid, whatever its rates: the kinematic corner"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TyreModel">
      <Enumeration>
        <Item name="linear" value="1" description="Linear in slip with load-sensitive cornering stiffness up to half the friction limit mu Fz, saturating at it"/>
        <Item name="magic_formula" value="2" description="Magic Formula (Bakker &amp; Pacejka 1989) with the same small-slip stiffness, peak mu Fz"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Time events and state changes of the FMU"/>
    <Category name="logStatusWarning" description="Messages that come with a Warning status"/>
    <Category name="logStatusDiscard" description="Messages that come with a Discard status"/>
    <Category name="logStatusError" description="Messages that come with an Error status"/>
    <Category name="logStatusFatal" description="Messages that come with a Fatal status"/>
    <Category name="logAll" description="Every call of the FMI API and its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" tolerance="0.000001" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_angle" valueReference="1" description="Steering-wheel angle (manoeuvre = external, angle control; the initial angle in torque control); positive turns left" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="steering.torque" valueReference="2" description="Driver torque on the steering wheel (steering.control = torque)" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="-100" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.speed" valueReference="3" description="Forward speed u (held constant over each communication step)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="22.22222222222222" min="1" max="70"/>
    </ScalarVariable>
    <ScalarVariable name="road.z_fl" valueReference="4" description="Road height under the front-left wheel (road.profile = external)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road.z_fr" valueReference="5" description="Road height under the front-right wheel (road.profile = external)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road.z_rl" valueReference="6" description="Road height under the rear-left wheel (road.profile = external)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="road.z_rr" valueReference="7" description="Road height under the rear-right wheel (road.profile = external)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.mass" valueReference="8" description="Total mass m [estimated: curb 1090-1165 kg plus driver and kit]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1250" min="300" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.wheelbase" valueReference="9" description="Wheelbase L [published: saloon wheelbase 2630 mm (Wikipedia, Renault Logan; Za Rulem 2011/04)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.63" min="1.5" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cg_to_front_axle" valueReference="10" description="Vehicle CG to front axle a [estimated: 61 % front static load]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.026" min="0.3" max="4"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.cg_height" valueReference="11" description="Vehicle CG height above the ground (the sprung CG's height above the roll axis follows from it and the roll centres) [estimated: 0.52-0.57 m for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.55" min="0.2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.pitch_inertia" valueReference="12" description="Sprung pitch inertia [estimated: pitch radius of gyration about 1.2 m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1700" min="100" max="20000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.roll_inertia" valueReference="13" description="Sprung roll inertia about its CG I_xs [estimated: class value for a B-segment saloon]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="400" min="10" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.yaw_inertia" valueReference="14" description="Yaw inertia I_z [estimated: about m·a·b]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2000" min="100" max="20000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.roll_yaw_product" valueReference="15" description="Roll-yaw product of inertia I_xz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.track_front" valueReference="16" description="Front track between the contact points with the wheels straight ahead (ISO 8855), from the hardpoints: each wheel_center.y less its height times tan(static camber)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.track_rear" valueReference="17" description="Rear track [published: 14-inch wheels, the commonly quoted figure (Za Rulem 2011/04 gives 1481/1470 mm on 15-inch)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.456" min="0.8" max="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lambda_a" valueReference="18" description="Front-left control-arm length lambda_A = |OW| (seed eq 24), O where the arm's pivot axis crosses the ball joint's transverse plane, from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lambda_a" valueReference="19" description="Front-right control-arm length lambda_A = |OW| (seed eq 24), O where the arm's pivot axis crosses the ball joint's transverse plane, from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lambda_b" valueReference="20" description="Front-left arm pivot O to strut top mount lambda_B = |OF| in front view (seed eq 24), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lambda_b" valueReference="21" description="Front-right arm pivot O to strut top mount lambda_B = |OF| in front view (seed eq 24), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.phi" valueReference="22" description="Front-left angle Phi of the line OF to the y axis in front view (seed eq 25), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.phi" valueReference="23" description="Front-right angle Phi of the line OF to the y axis in front view (seed eq 25), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.omega0" valueReference="24" description="Front-left static control-arm angle Omega0 of OW to the y axis in front view (seed eq 25), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.omega0" valueReference="25" description="Front-right static control-arm angle Omega0 of OW to the y axis in front view (seed eq 25), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lambda_c" valueReference="26" description="Front-left knuckle lever lambda_C = |WC| in front view, from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lambda_c" valueReference="27" description="Front-right knuckle lever lambda_C = |WC| in front view, from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.knuckle_angle" valueReference="28" description="Front-left angle kappa from the line WF to WC in front view (seed Appendix 1), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.knuckle_angle" valueReference="29" description="Front-right angle kappa from the line WF to WC in front view (seed Appendix 1), from the hardpoints" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_offset" valueReference="30" description="Front-left strut top mount F behind the lower ball joint W in side view (lca_outer.x - top_mount.x): with the height, the caster" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_offset" valueReference="31" description="Front-right strut top mount F behind the lower ball joint W in side view (lca_outer.x - top_mount.x): with the height, the caster" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.hub_offset" valueReference="32" description="Front-left wheel centre ahead of the lower ball joint W in side view (wheel_center.x - lca_outer.x)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.hub_offset" valueReference="33" description="Front-right wheel centre ahead of the lower ball joint W in side view (wheel_center.x - lca_outer.x)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_stiffness" valueReference="34" description="Front-left strut spring stiffness along the strut k_s [estimated: 25.6 kN/m wheel rate over motion ratio 0.934 squared]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="29340" min="2000" max="300000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_stiffness" valueReference="35" description="Front-right strut spring stiffness along the strut k_s [estimated: 25.6 kN/m wheel rate over motion ratio 0.934 squared]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="29340" min="2000" max="300000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_damping" valueReference="36" description="Front-left strut damping along the strut c_s [estimated: 1770 N s/m at the wheel over motion ratio 0.934 squared]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2030" min="0" max="50000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_damping" valueReference="37" description="Front-right strut damping along the strut c_s [estimated: 1770 N s/m at the wheel over motion ratio 0.934 squared]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2030" min="0" max="50000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.unsprung_mass" valueReference="38" description="Front-left unsprung mass [estimated: 35-40 kg per front corner]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="37" min="5" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.unsprung_mass" valueReference="39" description="Front-right unsprung mass [estimated: 35-40 kg per front corner]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="37" min="5" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.anti_roll_bar" valueReference="40" description="Front anti-roll bar roll stiffness [estimated: 24.5 mm bar (published diameter, auto55.be), stiffness estimated]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="12000" min="0" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.wheel_roll_inertia" valueReference="41" description="Knuckle + wheel inertia about the longitudinal axis (each front corner) [estimated: 15 kg wheel and tyre about a diameter, plus knuckle]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.4" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.static_toe" valueReference="42" description="Front-left static toe-in with the rack centred (ISO 8855: the wheel's front turned inboard positive); sets the tie-rod length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-0.08726646259971647" max="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.roll_rate_slip" valueReference="43" description="Front roll-rate slip C_beta_f (seed eq 46)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rl.wheel_rate" valueReference="44" description="Rear-left vertical wheel rate [estimated: 1.5 Hz rear ride frequency]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="21000" min="1000" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rr.wheel_rate" valueReference="45" description="Rear-right vertical wheel rate [estimated: 1.5 Hz rear ride frequency]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="21000" min="1000" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rl.damping" valueReference="46" description="Rear-left damping at the wheel [estimated: damping ratio 0.3 on the rear quarter]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1280" min="0" max="50000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rr.damping" valueReference="47" description="Rear-right damping at the wheel [estimated: damping ratio 0.3 on the rear quarter]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1280" min="0" max="50000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rl.unsprung_mass" valueReference="48" description="Rear-left unsprung mass [estimated: 30-35 kg per rear corner]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="32" min="5" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rr.unsprung_mass" valueReference="49" description="Rear-right unsprung mass [estimated: 30-35 kg per rear corner]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="32" min="5" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.anti_roll_bar" valueReference="50" description="Rear anti-roll (twist-beam) roll stiffness [estimated: twist-beam roll stiffness folded into the rear wheel rate]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0" min="0" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.pivot_height" valueReference="51" description="Twist beam: height of the arms' body pivots above the ground [estimated: bushes just above the wheel centre, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.pivot_lateral" valueReference="52" description="Twist beam: lateral distance of each pivot from the centreline [estimated: bushes inside the rear wheel arches]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.58" min="0.1" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.arm_length" valueReference="53" description="Twist beam: pivots to wheel centres, longitudinal [estimated: B-segment twist-beam arms 0.4-0.5 m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.45" min="0.1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.beam_offset" valueReference="54" description="Twist beam: pivots to the beam's shear centre, longitudinal (0: trailing arms; arm_length: rigid axle) [estimated: cross beam near the pivots (open section), as on small FWD cars]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.shear_centre_height" valueReference="55" description="Twist beam: height of the beam's shear centre above the ground [estimated: open-section beam just below the pivot line]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.27" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.roll_steer" valueReference="56" description="Rear roll steer C_dphi_r (seed eq 46): the twist beam's steer per body roll from its bushes and arms (the front's follows from the tie rods)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.roll_rate_slip" valueReference="57" description="Rear roll-rate slip C_beta_r (seed eq 46)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.vertical_stiffness" valueReference="58" description="Front-left tyre vertical stiffness k_t [estimated: 180-220 kN/m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000" min="20000" max="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.vertical_stiffness" valueReference="59" description="Front-right tyre vertical stiffness k_t [estimated: 180-220 kN/m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000" min="20000" max="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.vertical_stiffness" valueReference="60" description="Rear-left tyre vertical stiffness k_t [estimated: 180-220 kN/m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000" min="20000" max="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.vertical_stiffness" valueReference="61" description="Rear-right tyre vertical stiffness k_t [estimated: 180-220 kN/m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000" min="20000" max="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.cornering_stiffness" valueReference="62" description="Front-left cornering stiffness at the static load [estimated: the tyre's own: with the front axle's compliance steer and camber it gives half the 90 kN/rad effective axle value]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" displayUnit="N/deg" start="44800" min="1000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.cornering_stiffness" valueReference="63" description="Front-right cornering stiffness at the static load [estimated: the tyre's own: with the front axle's compliance steer and camber it gives half the 90 kN/rad effective axle value]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" displayUnit="N/deg" start="44800" min="1000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.cornering_stiffness" valueReference="64" description="Rear-left cornering stiffness at the static load [estimated: half the 95 kN/rad effective axle value]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" displayUnit="N/deg" start="47500" min="1000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.cornering_stiffness" valueReference="65" description="Rear-right cornering stiffness at the static load [estimated: half the 95 kN/rad effective axle value]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" displayUnit="N/deg" start="47500" min="1000" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.relaxation_length" valueReference="66" description="Front-left lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none [estimated: of the order of the wheel radius at the nominal load (Pacejka 2006), 0.295-0.311 m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.relaxation_length" valueReference="67" description="Front-right lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none [estimated: of the order of the wheel radius at the nominal load (Pacejka 2006), 0.295-0.311 m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.relaxation_length" valueReference="68" description="Rear-left lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none [estimated: of the order of the wheel radius at the nominal load (Pacejka 2006), 0.295-0.311 m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.relaxation_length" valueReference="69" description="Rear-right lateral relaxation length: the distance rolled over which the lateral force follows a change of slip (first-order lag, time constant relaxation_length / speed); 0 for none [estimated: of the order of the wheel radius at the nominal load (Pacejka 2006), 0.295-0.311 m for 185/65 R15]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.vertical_damping" valueReference="70" description="Tyre vertical damping c_t (every tyre) [estimated: small tyre damping, typical for passenger tyres]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="150" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rear_wheel_radius" valueReference="71" description="Rear loaded wheel radius R_w (the front wheels' follows from suspension.f*.wheel_center.z) [estimated: 185/65 R15 loaded (0.311 m unloaded)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.295" min="0.15" max="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.front.camber_stiffness" valueReference="72" description="Front camber stiffness per tyre [estimated: about a fifteenth of the cornering stiffness]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" displayUnit="N/deg" start="3000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rear.camber_stiffness" valueReference="73" description="Rear camber stiffness per tyre [estimated: about a fifteenth of the cornering stiffness]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/rad" displayUnit="N/deg" start="3000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.front.overturning_coefficient" valueReference="74" description="Front overturning moment per lateral force C_Tf (seed eq 49)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rear.overturning_coefficient" valueReference="75" description="Rear overturning moment per lateral force C_Tr (seed eq 49)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-0.5" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.load_sensitivity" valueReference="76" description="Cornering stiffness load sensitivity: C = C0 (Fz/Fz0)(1 + e (1 - Fz/Fz0)) [estimated: degressive cornering stiffness of passenger tyres]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.friction" valueReference="77" description="Tyre-road friction coefficient: the lateral force's limit mu Fz (the Magic Formula's peak) [estimated: dry asphalt]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0.05" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.mf_shape" valueReference="78" description="Magic Formula shape factor C [estimated: the usual lateral-force shape factor, Bakker &amp; Pacejka 1989]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.3" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.mf_curvature" valueReference="79" description="Magic Formula curvature factor E [estimated: moderate fall-off beyond the peak]" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.5" min="-10" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.pneumatic_trail" valueReference="80" description="Pneumatic trail t_p: the aligning moment -t_p Fy, in the kingpin moments and the yaw balance [estimated: 20-40 mm at small slip]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03" min="0" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rolling_resistance" valueReference="81" description="Rolling-resistance coefficient f_r (-f_r Fz at each wheel; the front wheels drive against the sum) [estimated: passenger tyres on asphalt, 0.010-0.015]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.012" min="0" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_gain" valueReference="82" description="Rack gain c: rack travel per radian of pinion (steering-wheel) angle [estimated: 47.1 mm per pinion revolution, within 40-55 mm/rev for the class: 18.1:1 on centre]" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/rad" displayUnit="mm/rev" start="0.0075" min="0.002" max="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_travel" valueReference="83" description="Rack travel from centre to either lock (the linkage must assemble over all of it) [estimated: 29 deg outer and 38 deg inner wheel at lock: a 10.5 m kerb-to-kerb turning circle, 3.0 turns lock to lock]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.071" min="0.01" max="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="steering.inertia" valueReference="84" description="Inertia at the steering wheel (torque control) [estimated: wheel + column 0.04 kg m² plus reflected rack and road wheels]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.05" min="0.001" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="steering.damping" valueReference="85" description="Damping at the steering wheel (torque control) [estimated: column damping]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="steering.friction" valueReference="86" description="Coulomb friction at the steering wheel, smoothed (torque control) [estimated: rack friction ~150 N at a 7 mm pinion radius]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="1.2" min="0" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="seat.mass" valueReference="87" description="Seat + driver mass on the seat spring (part of the sprung mass) [estimated: driver's trunk and cushion carried by the seat spring]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60" min="1" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="seat.stiffness" valueReference="88" description="Seat stiffness [estimated: 4 Hz seat mode with 60 kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="38000" min="1000" max="500000"/>
    </ScalarVariable>
    <ScalarVariable name="seat.damping" valueReference="89" description="Seat damping [estimated: damping ratio 0.3 of the seat mode]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="900" min="0" max="20000"/>
    </ScalarVariable>
    <ScalarVariable name="seat.x" valueReference="90" description="Seat position ahead of the sprung CG [estimated: front seat just ahead of the CG of a B-segment saloon]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="-3" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="seat.y" valueReference="91" description="Seat position left of the sprung CG [estimated: left-hand-drive driver seat]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.35" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.steering_amplitude" valueReference="92" description="Steering-wheel amplitude of iso7401_step/sine and iso4138_constant_steer; 0 = the steady turn's angle at manoeuvre.target_lateral_acceleration (ISO 7401) or i_s L/R (ISO 4138)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-12.566370614359172" max="12.566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.target_lateral_acceleration" valueReference="93" description="ISO 7401 reference steady-state lateral acceleration: the automatic amplitude is the steering-wheel angle of the steady turn at vehicle.speed that reaches it (refused at initialisation if none does)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="4" min="0.1" max="12"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.start_time" valueReference="94" description="ISO 7401: time the steering input starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1" min="0" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.steering_rate" valueReference="95" description="ISO 7401 step: steering-wheel ramp rate (200-500 deg/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="6.981317007977318" min="0.017453292519943295" max="87.26646259971648"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.sine_frequency" valueReference="96" description="ISO 7401 sine: frequency of the single period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.5" min="0.05" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.radius" valueReference="97" description="ISO 4138 constant radius (and the automatic constant-steer angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100" min="10" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.initial_speed" valueReference="98" description="ISO 4138: speed at the start of the slow speed ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="5" min="1" max="70"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.speed_ramp" valueReference="99" description="ISO 4138: speed ramp (quasi-steady: keeps a_y increments small)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.25" min="0" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.lane_offset" valueReference="100" description="ISO 3888-1: lateral offset of lane 3 (centreline to centreline)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.5" min="0.5" max="6"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.approach" valueReference="101" description="ISO 3888-1: distance from the start to the first gate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20" min="0" max="500"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.driver_preview" valueReference="102" description="Preview driver: look-ahead time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.45" min="0.1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.driver_gain" valueReference="103" description="Preview driver: gain on the curvature to the preview point" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.release_angle" valueReference="104" description="Steering release: steering-wheel angle held before the release" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="4.71238898038469" min="-12.566370614359172" max="12.566370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.release_time" valueReference="105" description="Steering release: time the wheel is let go" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="3" min="1" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre.release_speed" valueReference="106" description="Steering release: constant low speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" start="2.7777777777777777" min="0.5" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.width" valueReference="107" description="Overall width b (sets the ISO 3888-1 gates) [published: 4288 x 1740 x 1534 mm (Wikipedia, Renault Logan; Za Rulem 2011/04)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.74" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.length" valueReference="108" description="Overall length (footprint for cone hits) [published: 4288 x 1740 x 1534 mm (Wikipedia, Renault Logan; Za Rulem 2011/04)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="4.288" min="2" max="8"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="109" description="solver.method = rk4: the fixed internal step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001" min="0.00001" max="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="body.heave" valueReference="110" description="Body heave at the sprung CG from static" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="111" description="Body pitch (nose down positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.heave_acceleration" valueReference="112" description="Vertical acceleration of the sprung CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_acceleration" valueReference="113" description="Pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll_acceleration" valueReference="114" description="Roll acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat.acceleration" valueReference="115" description="Vertical acceleration of the seat (driver)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.sprung_accel_rms" valueReference="116" description="Running RMS of the sprung-mass vertical acceleration since ride.measurement_start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.seat_accel_rms" valueReference="117" description="Running RMS of the seat vertical acceleration since ride.measurement_start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.vertical_force" valueReference="118" description="Front-left wheel load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.vertical_force" valueReference="119" description="Front-right wheel load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.vertical_force" valueReference="120" description="Rear-left wheel load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.vertical_force" valueReference="121" description="Rear-right wheel load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.deflection" valueReference="122" description="Front-left tyre deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.deflection" valueReference="123" description="Front-right tyre deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.deflection" valueReference="124" description="Rear-left tyre deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.deflection" valueReference="125" description="Rear-right tyre deflection" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.slip_angle" valueReference="126" description="Front-left slip angle of the wheel (its lateral force follows it through tyre.fl.relaxation_length)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.slip_angle" valueReference="127" description="Front-right slip angle of the wheel (its lateral force follows it through tyre.fr.relaxation_length)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.slip_angle" valueReference="128" description="Rear-left slip angle of the wheel (its lateral force follows it through tyre.rl.relaxation_length)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.slip_angle" valueReference="129" description="Rear-right slip angle of the wheel (its lateral force follows it through tyre.rr.relaxation_length)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fl.lateral_force" valueReference="130" description="Front-left lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.fr.lateral_force" valueReference="131" description="Front-right lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rl.lateral_force" valueReference="132" description="Rear-left lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.rr.lateral_force" valueReference="133" description="Rear-right lateral force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.arm_angle" valueReference="134" description="Front-left control-arm rotation Omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.arm_angle" valueReference="135" description="Front-right control-arm rotation Omega" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_deflection" valueReference="136" description="Front-left strut compression from static" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_deflection" valueReference="137" description="Front-right strut compression from static" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_rate" valueReference="138" description="Front-left strut compression rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_rate" valueReference="139" description="Front-right strut compression rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.wheel_travel" valueReference="140" description="Front-left wheel-centre travel relative to the body (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.wheel_travel" valueReference="141" description="Front-right wheel-centre travel relative to the body (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.camber_change" valueReference="142" description="Front-left camber change from wheel travel (top outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.camber_change" valueReference="143" description="Front-right camber change from wheel travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.track_change" valueReference="144" description="Front-left contact-point lateral movement (outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.track_change" valueReference="145" description="Front-right contact-point lateral movement (outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.motion_ratio" valueReference="146" description="Front-left motion ratio (strut compression per wheel travel)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.motion_ratio" valueReference="147" description="Front-right motion ratio" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rl.travel" valueReference="148" description="Rear-left wheel travel relative to the body (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rr.travel" valueReference="149" description="Rear-right wheel travel relative to the body (up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.road_wheel_angle_fl" valueReference="150" description="Front-left road-wheel angle: the linkage's (steering.fl.toe's) and the compliance steer" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.road_wheel_angle_fr" valueReference="151" description="Front-right road-wheel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_angle_applied" valueReference="152" description="Steering-wheel angle acting (imposed, or integrated in torque control)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_rate" valueReference="153" description="Steering-wheel angular rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="steering.kingpin_moment_fl" valueReference="154" description="Front-left moment about the steering axis of the tyre forces and aligning moment (positive steers left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="steering.kingpin_moment_fr" valueReference="155" description="Front-right kingpin moment" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_torque" valueReference="156" description="Steering-wheel torque needed to hold the wheels" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="steering.camber_from_steer_fl" valueReference="157" description="Front-left camber change from steering about the kingpin axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.camber_from_steer_fr" valueReference="158" description="Front-right camber change from steering" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.lift" valueReference="159" description="Front-axle lift from steering geometry (mean of the contact drops)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="handling.yaw_rate" valueReference="160" description="Yaw rate r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="handling.lateral_acceleration" valueReference="161" description="Lateral acceleration of the CG a_y = dv/dt + u r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="handling.lateral_velocity" valueReference="162" description="Lateral velocity of the CG v" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="handling.sideslip" valueReference="163" description="Sideslip angle at the CG beta = atan(v/u)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="handling.roll_angle" valueReference="164" description="Body roll angle (positive: right side down, as in a left turn)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="handling.roll_rate" valueReference="165" description="Body roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="handling.overturning_moment_front" valueReference="166" description="Front tyres' overturning moment C_Tf F_yf (seed eq 49)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="handling.overturning_moment_rear" valueReference="167" description="Rear tyres' overturning moment C_Tr F_yr (seed eq 49)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="handling.load_transfer_ratio" valueReference="168" description="Lateral load transfer ratio (right - left)/total wheel load" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="path.x" valueReference="169" description="CG position x in the ground frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="path.y" valueReference="170" description="CG position y in the ground frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="path.yaw" valueReference="171" description="Heading angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="road.height_fl" valueReference="172" description="Road height under the front-left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road.height_fr" valueReference="173" description="Road height under the front-right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road.height_rl" valueReference="174" description="Road height under the rear-left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="road.height_rr" valueReference="175" description="Road height under the rear-right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="dlc.cones_hit" valueReference="176" description="ISO 3888-1: cones touched by the vehicle footprint so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dlc.peak_lateral_acceleration" valueReference="177" description="Largest |a_y| so far: read at the integration's steps, and between them at the vertex of the parabola through the samples around each maximum" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dlc.peak_load_transfer" valueReference="178" description="Largest |load transfer ratio| so far, read as dlc.peak_lateral_acceleration is" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="release.residual_angle" valueReference="179" description="Steering release: steering-wheel angle now (after the release)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="release.return_time" valueReference="180" description="Steering release: time from the release to 10 % of the released angle (-1 until then)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.sprung_mass" valueReference="181" description="Sprung mass m - 2 m_uf - 2 m_ur (seat included)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.wheel_rate" valueReference="182" description="Linearised front wheel rate at the contact point" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="handling.roll_stiffness" valueReference="183" description="Roll stiffness: per axle t^2 k_w/2 + bar in series with the tyres" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="handling.understeer_gradient" valueReference="184" description="Tyre understeer gradient K = m b/(L C_f) - m a/(L C_r) at static loads (road wheel)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad.s2/m" displayUnit="deg/g"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="185" description="solver.method = tsit5 or dopri5: the largest internal step (the tolerance is the one the importer gives with the experiment, else the DefaultExperiment's)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.04" min="0.0001" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="path.distance" valueReference="186" description="Distance travelled, the integral of the forward speed (the road's coordinate under the front axle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.kingpin_inclination" valueReference="187" description="Front-left kingpin inclination: front-view angle of the axis W-F to the vertical, top inboard positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.kingpin_inclination" valueReference="188" description="Front-right kingpin inclination: front-view angle of the axis W-F to the vertical, top inboard positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.scrub_radius" valueReference="189" description="Front-left scrub radius: the contact point outboard of where the axis meets the ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.scrub_radius" valueReference="190" description="Front-right scrub radius: the contact point outboard of where the axis meets the ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.caster" valueReference="191" description="Front-left caster: side-view angle of the axis to the vertical, top rearward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.caster" valueReference="192" description="Front-right caster: side-view angle of the axis to the vertical, top rearward positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.caster_trail" valueReference="193" description="Front-left caster trail: how far ahead of the contact point the axis meets the ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.caster_trail" valueReference="194" description="Front-right caster trail: how far ahead of the contact point the axis meets the ground" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.front.roll_centre_height" valueReference="195" description="Front kinematic roll centre above the ground line through the front contact points (from the knuckles' instant centres)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rear.roll_centre_height" valueReference="196" description="Rear kinematic roll centre above the ground line through the rear contact points (from the twist beam)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rl.camber_change" valueReference="197" description="Rear-left camber change against the body from the twist beam in roll (top outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rr.camber_change" valueReference="198" description="Rear-right camber change against the body from the twist beam in roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pull.holding_torque" valueReference="199" description="Straight pull: steering-wheel torque that holds the wheel straight (the value at hands-off once released)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="pull.lateral_drift" valueReference="200" description="Straight pull: lateral deviation since hands-off (left positive), held once 100 m are covered" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pull.yaw_drift" valueReference="201" description="Straight pull: heading change since hands-off (left positive), held once 100 m are covered" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="ride.sprung_accel_wk_rms" valueReference="202" description="Running RMS of the ISO 2631-1 Wk-weighted sprung-mass vertical acceleration since ride.measurement_start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.seat_accel_wk_rms" valueReference="203" description="Running RMS of the ISO 2631-1 Wk-weighted seat vertical acceleration since ride.measurement_start (the comfort measure for the driver)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.sprung_accel_wk" valueReference="204" description="ISO 2631-1 Wk-weighted sprung-mass vertical acceleration (its RMS over a window, e.g. past a start-up transient, is the comfort measure)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.seat_accel_wk" valueReference="205" description="ISO 2631-1 Wk-weighted seat vertical acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.measurement_start" valueReference="206" description="Start of the ride measurement: the running RMS outputs (ride.*_rms) average from this time on, leaving out a start-up transient (0: from the start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.roll_arm" valueReference="207" description="Sprung CG height above the roll axis through the static roll centres, h" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ride.sprung_accel_wk_rms_spectral" valueReference="208" description="Stationary ISO 2631-1 Wk-weighted RMS of the sprung-mass vertical acceleration on the ISO 8608 road of road.class at the current speed: the expectation the running RMS tends to on a long road, from the model linearised about straight running (no road seed; 0 off an ISO 8608 road)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.seat_accel_wk_rms_spectral" valueReference="209" description="Stationary ISO 2631-1 Wk-weighted RMS of the seat vertical acceleration on the ISO 8608 road of road.class at the current speed (the noise-free comfort measure; no road seed; 0 off an ISO 8608 road)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ride.dynamic_load_spectral" valueReference="210" description="Largest stationary RMS of a tyre's dynamic load over its static load on that road: the linearised ride outputs hold while it stays below about 0.3 (a wheel lifts off at -1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rl.track_change" valueReference="211" description="Rear-left contact-point lateral movement against the body from the twist beam's scrub in roll (outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.rr.track_change" valueReference="212" description="Rear-right contact-point lateral movement against the body (outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.static_toe" valueReference="213" description="Front-right static toe-in with the rack centred (ISO 8855: the wheel's front turned inboard positive); sets the tie-rod length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-0.08726646259971647" max="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.tierod_outer.x" valueReference="214" description="Front-left outer tie-rod joint T on the steering arm, the wheel straight ahead: x (vehicle axes, ISO 8855) [estimated: steering arm 140 mm behind the ball joint, 59 mm inboard of it (57 % Ackermann on centre), at the wheel centre's height]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.129" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.tierod_outer.y" valueReference="215" description="Front-left outer tie-rod joint T on the steering arm, the wheel straight ahead: y (vehicle axes, ISO 8855) [estimated: steering arm 140 mm behind the ball joint, 59 mm inboard of it (57 % Ackermann on centre), at the wheel centre's height]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.621" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.tierod_outer.z" valueReference="216" description="Front-left outer tie-rod joint T on the steering arm, the wheel straight ahead: z (vehicle axes, ISO 8855) [estimated: steering arm 140 mm behind the ball joint, 59 mm inboard of it (57 % Ackermann on centre), at the wheel centre's height]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2964" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.tierod_inner.x" valueReference="217" description="Front-left inner tie-rod joint I on the rack, centred: x (vehicle axes, ISO 8855) [estimated: rack square to the car behind the axle, joints 0.54 m apart; height placed for 0.1 deg toe-out at 55 mm of bump and of rebound]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.129" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.tierod_inner.y" valueReference="218" description="Front-left inner tie-rod joint I on the rack, centred: y (vehicle axes, ISO 8855) [estimated: rack square to the car behind the axle, joints 0.54 m apart; height placed for 0.1 deg toe-out at 55 mm of bump and of rebound]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2709" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.tierod_inner.z" valueReference="219" description="Front-left inner tie-rod joint I on the rack, centred: z (vehicle axes, ISO 8855) [estimated: rack square to the car behind the axle, joints 0.54 m apart; height placed for 0.1 deg toe-out at 55 mm of bump and of rebound]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3129" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.tierod_outer.x" valueReference="220" description="Front-right outer tie-rod joint T on the steering arm, the wheel straight ahead: x (vehicle axes, ISO 8855) [estimated: steering arm 140 mm behind the ball joint, 59 mm inboard of it (57 % Ackermann on centre), at the wheel centre's height]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.129" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.tierod_outer.y" valueReference="221" description="Front-right outer tie-rod joint T on the steering arm, the wheel straight ahead: y (vehicle axes, ISO 8855) [estimated: steering arm 140 mm behind the ball joint, 59 mm inboard of it (57 % Ackermann on centre), at the wheel centre's height]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.621" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.tierod_outer.z" valueReference="222" description="Front-right outer tie-rod joint T on the steering arm, the wheel straight ahead: z (vehicle axes, ISO 8855) [estimated: steering arm 140 mm behind the ball joint, 59 mm inboard of it (57 % Ackermann on centre), at the wheel centre's height]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2964" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.tierod_inner.x" valueReference="223" description="Front-right inner tie-rod joint I on the rack, centred: x (vehicle axes, ISO 8855) [estimated: rack square to the car behind the axle, joints 0.54 m apart; height placed for 0.1 deg toe-out at 55 mm of bump and of rebound]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.129" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.tierod_inner.y" valueReference="224" description="Front-right inner tie-rod joint I on the rack, centred: y (vehicle axes, ISO 8855) [estimated: rack square to the car behind the axle, joints 0.54 m apart; height placed for 0.1 deg toe-out at 55 mm of bump and of rebound]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.2709" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.tierod_inner.z" valueReference="225" description="Front-right inner tie-rod joint I on the rack, centred: z (vehicle axes, ISO 8855) [estimated: rack square to the car behind the axle, joints 0.54 m apart; height placed for 0.1 deg toe-out at 55 mm of bump and of rebound]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3129" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="steering.ratio" valueReference="226" description="Overall steering ratio on centre at the design position, from the rack gain and the tie rods: steering-wheel angle over the mean road-wheel angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.toe" valueReference="227" description="Front-left toe-in: the road-wheel angle against the body, the wheel's front turned inboard positive (ISO 8855), from the tie rod at the current wheel travel and rack travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.toe" valueReference="228" description="Front-right toe-in (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.bump_steer" valueReference="229" description="Front-left bump steer: the toe-in's rate with the wheel-centre travel at the current state" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/m" displayUnit="deg/mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.bump_steer" valueReference="230" description="Front-right bump steer: d toe-in / d wheel travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/m" displayUnit="deg/mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.roll_steer" valueReference="231" description="Front-left roll steer C_dphi: the road-wheel angle's rate with body roll (the wheel travelling -t/2 per radian), from the tie rod (seed eq 46's coefficient)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.roll_steer" valueReference="232" description="Front-right roll steer C_dphi (the wheel travelling +t/2 per radian of roll)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.ratio" valueReference="233" description="Front-left instantaneous ratio: d steering-wheel angle / d road-wheel angle" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.ratio" valueReference="234" description="Front-right instantaneous ratio" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="steering.fl.tie_rod_force" valueReference="235" description="Front-left tie-rod tension holding the kingpin moment" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="steering.fr.tie_rod_force" valueReference="236" description="Front-right tie-rod tension" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_force" valueReference="237" description="Force the pinion applies to the rack to hold it, towards the left" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="steering.bump_steer_difference" valueReference="238" description="Front bump-steer difference, left less right: the axle steer (left positive) per metre of heave is minus half of it" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/m" displayUnit="deg/mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.ackermann_percentage" valueReference="239" description="Ackermann percentage at the current steer: 100 (cot d_o - cot d_i) l/w with each wheel's angle from its straight-ahead value (within 5 deg of mean steer on centre, the straight line between its values at -5 and +5 deg at the current travel)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.static_camber" valueReference="240" description="Front-left static camber at the design position, top outboard positive (ISO 8855); with the static toe it sets the wheel's spin axis on the knuckle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-0.08726646259971647" max="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.static_camber" valueReference="241" description="Front-right static camber at the design position, top outboard positive (ISO 8855)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-0.08726646259971647" max="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="vehicle.front_brake_fraction" valueReference="242" description="The front axle's share of the braking force, for suspension.f*.anti_dive (the model does not brake) [estimated: front discs and rear drums: 0.65-0.75 of the braking at moderate deceleration]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.7" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.recession" valueReference="243" description="Front-left wheel-centre movement forward against the design position (negative: recession)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.recession" valueReference="244" description="Front-right wheel-centre movement forward against the design position (negative: recession)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.anti_dive" valueReference="245" description="Front-left anti-dive, %: the side-view slope of the contact point's path over h/l, times vehicle.front_brake_fraction (brakes at the contact patch)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.anti_dive" valueReference="246" description="Front-right anti-dive, %" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.anti_lift" valueReference="247" description="Front-left anti-lift in traction, %: the side-view slope of the wheel centre's path over h/l (front-wheel drive through the wheel centre)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.anti_lift" valueReference="248" description="Front-right anti-lift in traction, %" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front.x" valueReference="249" description="Front-left lower arm's front bushing, a point of its pivot axis: x [estimated: arm pivot axis fore and aft, 150 mm ahead of the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.161" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front.y" valueReference="250" description="Front-left lower arm's front bushing, a point of its pivot axis: y [estimated: arm pivot axis fore and aft, 150 mm ahead of the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3209" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front.z" valueReference="251" description="Front-left lower arm's front bushing, a point of its pivot axis: z [estimated: arm pivot axis fore and aft, 150 mm ahead of the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2364" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear.x" valueReference="252" description="Front-left lower arm's rear bushing, a second point of its pivot axis: x [estimated: arm pivot axis fore and aft, 150 mm behind the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.139" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear.y" valueReference="253" description="Front-left lower arm's rear bushing, a second point of its pivot axis: y [estimated: arm pivot axis fore and aft, 150 mm behind the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.3209" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear.z" valueReference="254" description="Front-left lower arm's rear bushing, a second point of its pivot axis: z [estimated: arm pivot axis fore and aft, 150 mm behind the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2364" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_outer.x" valueReference="255" description="Front-left lower ball joint W: x [estimated: 360 mm control arm 5 deg below horizontal at the design load, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_outer.y" valueReference="256" description="Front-left lower ball joint W: y [estimated: 360 mm control arm 5 deg below horizontal at the design load, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.6796" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_outer.z" valueReference="257" description="Front-left lower ball joint W: z [estimated: 360 mm control arm 5 deg below horizontal at the design load, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.205" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_lower.x" valueReference="258" description="Front-left strut axis' point on the knuckle (the axis runs from it through the top mount): x [estimated: at the ball joint: the strut on the kingpin axis]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_lower.y" valueReference="259" description="Front-left strut axis' point on the knuckle (the axis runs from it through the top mount): y [estimated: at the ball joint: the strut on the kingpin axis]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.6796" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.strut_lower.z" valueReference="260" description="Front-left strut axis' point on the knuckle (the axis runs from it through the top mount): z [estimated: at the ball joint: the strut on the kingpin axis]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.205" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount.x" valueReference="261" description="Front-left strut top mount F: x [estimated: 12.5 deg kingpin inclination and 2 deg caster at the design position, within the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0111" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount.y" valueReference="262" description="Front-left strut top mount F: y [estimated: 12.5 deg kingpin inclination and 2 deg caster at the design position, within the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.5396" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount.z" valueReference="263" description="Front-left strut top mount F: z [estimated: 12.5 deg kingpin inclination and 2 deg caster at the design position, within the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.8364" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.wheel_center.x" valueReference="264" description="Front-left wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): x [published: half the 1466 mm front track; 295 mm loaded radius of a 185/65 R15 (estimated)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.wheel_center.y" valueReference="265" description="Front-left wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): y [published: half the 1466 mm front track; 295 mm loaded radius of a 185/65 R15 (estimated)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.733" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.wheel_center.z" valueReference="266" description="Front-left wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): z [published: half the 1466 mm front track; 295 mm loaded radius of a 185/65 R15 (estimated)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.295" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front.x" valueReference="267" description="Front-right lower arm's front bushing, a point of its pivot axis: x [estimated: arm pivot axis fore and aft, 150 mm ahead of the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.161" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front.y" valueReference="268" description="Front-right lower arm's front bushing, a point of its pivot axis: y [estimated: arm pivot axis fore and aft, 150 mm ahead of the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.3209" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front.z" valueReference="269" description="Front-right lower arm's front bushing, a point of its pivot axis: z [estimated: arm pivot axis fore and aft, 150 mm ahead of the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2364" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear.x" valueReference="270" description="Front-right lower arm's rear bushing, a second point of its pivot axis: x [estimated: arm pivot axis fore and aft, 150 mm behind the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.139" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear.y" valueReference="271" description="Front-right lower arm's rear bushing, a second point of its pivot axis: y [estimated: arm pivot axis fore and aft, 150 mm behind the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.3209" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear.z" valueReference="272" description="Front-right lower arm's rear bushing, a second point of its pivot axis: z [estimated: arm pivot axis fore and aft, 150 mm behind the ball joint's plane]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.2364" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_outer.x" valueReference="273" description="Front-right lower ball joint W: x [estimated: 360 mm control arm 5 deg below horizontal at the design load, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_outer.y" valueReference="274" description="Front-right lower ball joint W: y [estimated: 360 mm control arm 5 deg below horizontal at the design load, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.6796" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_outer.z" valueReference="275" description="Front-right lower ball joint W: z [estimated: 360 mm control arm 5 deg below horizontal at the design load, usual for the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.205" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_lower.x" valueReference="276" description="Front-right strut axis' point on the knuckle (the axis runs from it through the top mount): x [estimated: at the ball joint: the strut on the kingpin axis]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.011" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_lower.y" valueReference="277" description="Front-right strut axis' point on the knuckle (the axis runs from it through the top mount): y [estimated: at the ball joint: the strut on the kingpin axis]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.6796" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.strut_lower.z" valueReference="278" description="Front-right strut axis' point on the knuckle (the axis runs from it through the top mount): z [estimated: at the ball joint: the strut on the kingpin axis]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.205" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount.x" valueReference="279" description="Front-right strut top mount F: x [estimated: 12.5 deg kingpin inclination and 2 deg caster at the design position, within the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.0111" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount.y" valueReference="280" description="Front-right strut top mount F: y [estimated: 12.5 deg kingpin inclination and 2 deg caster at the design position, within the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.5396" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount.z" valueReference="281" description="Front-right strut top mount F: z [estimated: 12.5 deg kingpin inclination and 2 deg caster at the design position, within the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.8364" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.wheel_center.x" valueReference="282" description="Front-right wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): x [published: half the 1466 mm front track; 295 mm loaded radius of a 185/65 R15 (estimated)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0" min="-2" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.wheel_center.y" valueReference="283" description="Front-right wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): y [published: half the 1466 mm front track; 295 mm loaded radius of a 185/65 R15 (estimated)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.733" min="-2" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.wheel_center.z" valueReference="284" description="Front-right wheel centre C, the wheel straight ahead; its height is the loaded radius times cos(static camber): z [published: half the 1466 mm front track; 295 mm loaded radius of a 185/65 R15 (estimated)]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.295" min="-0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.wheel_radius" valueReference="285" description="Front-left loaded wheel radius: wheel_center.z over cos(static camber), the wheel's lowest point on the ground at the design position" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.wheel_radius" valueReference="286" description="Front-right loaded wheel radius: wheel_center.z over cos(static camber), the wheel's lowest point on the ground at the design position" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.radial_rate" valueReference="287" description="Front-left lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 8 kN/mm: the front bushing carries the arm's lateral load and is made stiff across its axis, 5-10 kN/mm in the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="8000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.axial_rate" valueReference="288" description="Front-left lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 1 kN/mm: a rubber sleeve is 5-10 times softer along its axis than across it]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="1000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.radial_rate" valueReference="289" description="Front-left lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 2.5 kN/mm: the rear bushing is the soft one, for the wheel's longitudinal compliance over bumps]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="2500000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.axial_rate" valueReference="290" description="Front-left lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 0.5 kN/mm: longitudinal wheel-centre compliance of 1-2 mm/kN, usual for B-segment front axles]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="500000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.radial_rate" valueReference="291" description="Front-left strut top mount (at top_mount; axis along the strut's design axis): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 2 kN/mm: rubber top mounts of small cars, 1-3 kN/mm across the strut]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="2000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.axial_rate" valueReference="292" description="Front-left strut top mount (at top_mount; axis along the strut's design axis): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 1 kN/mm: along the strut the mount is in series with the spring and is several times softer than across it]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="1000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.radial_rate" valueReference="293" description="Front-right lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 8 kN/mm: the front bushing carries the arm's lateral load and is made stiff across its axis, 5-10 kN/mm in the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="8000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.axial_rate" valueReference="294" description="Front-right lower arm's front bushing (at lca_front; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 1 kN/mm: a rubber sleeve is 5-10 times softer along its axis than across it]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="1000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.radial_rate" valueReference="295" description="Front-right lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 2.5 kN/mm: the rear bushing is the soft one, for the wheel's longitudinal compliance over bumps]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="2500000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.axial_rate" valueReference="296" description="Front-right lower arm's rear bushing (at lca_rear; axis along the arm's pivot line): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 0.5 kN/mm: longitudinal wheel-centre compliance of 1-2 mm/kN, usual for B-segment front axles]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="500000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.radial_rate" valueReference="297" description="Front-right strut top mount (at top_mount; axis along the strut's design axis): rate across its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 2 kN/mm: rubber top mounts of small cars, 1-3 kN/mm across the strut]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="2000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.axial_rate" valueReference="298" description="Front-right strut top mount (at top_mount; axis along the strut's design axis): rate along its axis; suspension.joints = rigid makes every joint rigid (in kingpin kinematics, inf with the other rate inf makes this one rigid) [estimated: 1 kN/mm: along the strut the mount is in series with the spring and is several times softer than across it]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="1000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.compliance_steer" valueReference="299" description="Front-left compliance steer: the road-wheel angle the joints' deflection under the tyre's loads adds to the linkage's (vehicle z, left positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.compliance_steer" valueReference="300" description="Front-right compliance steer (vehicle z, left positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.compliance_camber" valueReference="301" description="Front-left compliance camber: the camber the joints' deflection under the tyre's loads adds (top outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.compliance_camber" valueReference="302" description="Front-right compliance camber (top outboard positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.compliance_wheel_centre_x" valueReference="303" description="Front-left wheel centre's compliant movement along vehicle x (ISO 8855): the joints' deflection under the tyre's loads against the static equilibrium" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.compliance_wheel_centre_y" valueReference="304" description="Front-left wheel centre's compliant movement along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.compliance_wheel_centre_z" valueReference="305" description="Front-left wheel centre's compliant movement along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.deflection_x" valueReference="306" description="Front-left lower arm's front bushing's deflection along vehicle x: where its point on the arm or strut sits against the body's, static load included (0 with suspension.joints = rigid)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.deflection_y" valueReference="307" description="Front-left lower arm's front bushing's deflection along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.deflection_z" valueReference="308" description="Front-left lower arm's front bushing's deflection along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.force_x" valueReference="309" description="Front-left lower arm's front bushing's force on the body along vehicle x: its rates times its deflection in its own axes (0 with suspension.joints = rigid: the kinematic corner carries no joint force)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.force_y" valueReference="310" description="Front-left lower arm's front bushing's force on the body along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_front_bushing.force_z" valueReference="311" description="Front-left lower arm's front bushing's force on the body along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.deflection_x" valueReference="312" description="Front-left lower arm's rear bushing's deflection along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.deflection_y" valueReference="313" description="Front-left lower arm's rear bushing's deflection along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.deflection_z" valueReference="314" description="Front-left lower arm's rear bushing's deflection along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.force_x" valueReference="315" description="Front-left lower arm's rear bushing's force on the body along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.force_y" valueReference="316" description="Front-left lower arm's rear bushing's force on the body along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.lca_rear_bushing.force_z" valueReference="317" description="Front-left lower arm's rear bushing's force on the body along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.deflection_x" valueReference="318" description="Front-left strut top mount's deflection along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.deflection_y" valueReference="319" description="Front-left strut top mount's deflection along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.deflection_z" valueReference="320" description="Front-left strut top mount's deflection along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.force_x" valueReference="321" description="Front-left strut top mount's force on the body along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.force_y" valueReference="322" description="Front-left strut top mount's force on the body along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fl.top_mount_bushing.force_z" valueReference="323" description="Front-left strut top mount's force on the body along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.compliance_wheel_centre_x" valueReference="324" description="Front-right wheel centre's compliant movement along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.compliance_wheel_centre_y" valueReference="325" description="Front-right wheel centre's compliant movement along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.compliance_wheel_centre_z" valueReference="326" description="Front-right wheel centre's compliant movement along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.deflection_x" valueReference="327" description="Front-right lower arm's front bushing's deflection along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.deflection_y" valueReference="328" description="Front-right lower arm's front bushing's deflection along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.deflection_z" valueReference="329" description="Front-right lower arm's front bushing's deflection along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.force_x" valueReference="330" description="Front-right lower arm's front bushing's force on the body along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.force_y" valueReference="331" description="Front-right lower arm's front bushing's force on the body along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_front_bushing.force_z" valueReference="332" description="Front-right lower arm's front bushing's force on the body along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.deflection_x" valueReference="333" description="Front-right lower arm's rear bushing's deflection along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.deflection_y" valueReference="334" description="Front-right lower arm's rear bushing's deflection along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.deflection_z" valueReference="335" description="Front-right lower arm's rear bushing's deflection along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.force_x" valueReference="336" description="Front-right lower arm's rear bushing's force on the body along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.force_y" valueReference="337" description="Front-right lower arm's rear bushing's force on the body along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.lca_rear_bushing.force_z" valueReference="338" description="Front-right lower arm's rear bushing's force on the body along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.deflection_x" valueReference="339" description="Front-right strut top mount's deflection along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.deflection_y" valueReference="340" description="Front-right strut top mount's deflection along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.deflection_z" valueReference="341" description="Front-right strut top mount's deflection along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.force_x" valueReference="342" description="Front-right strut top mount's force on the body along vehicle x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.force_y" valueReference="343" description="Front-right strut top mount's force on the body along vehicle y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.fr.top_mount_bushing.force_z" valueReference="344" description="Front-right strut top mount's force on the body along vehicle z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_mount.deflection" valueReference="345" description="The rack housing's displacement on the subframe along vehicle y, left positive (0 with suspension.joints = rigid)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_mount.force" valueReference="346" description="The rack mounting's force on the body along vehicle y: its rate times the displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_mount_rate" valueReference="347" description="Lateral rate of the rack housing's mounting on the subframe; suspension.joints = rigid makes it rigid (in kingpin kinematics, inf) [estimated: 10 kN/mm: two rubber-bushed clamps of the rack housing, 5-20 kN/mm in the class]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="10000000" min="1000"/>
    </ScalarVariable>
    <ScalarVariable name="manoeuvre" valueReference="0" description="Which manoeuvre drives the steering, speed and road" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Manoeuvre" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="steering.control" valueReference="1" description="Steering-wheel angle imposed, or driver torque with the column integrated" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SteeringControl" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.profile" valueReference="2" description="Road under the wheels" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadProfile" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road.class" valueReference="3" description="ISO 8608 road class (road.profile = iso8608)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RoadClass" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="road.seed" valueReference="4" description="Seed of the ISO 8608 road generator" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tyre.model" valueReference="5" description="Lateral tyre force law" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TyreModel" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="6" description="Internal integration method" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.joints" valueReference="7" description="The front axle's body-side joints: compliant at their rates, or all rigid (the kinematic corner)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Joints" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_steps" valueReference="8" description="Most internal steps (tried, rejected ones included) one communication step (DoStep) may take; a step that needs more returns an Error status" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1000000" min="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

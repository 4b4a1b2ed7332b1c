<?xml version="1.0"?>
<!-- fuzz_mutate seed: every muscle type on a forearm, a PIDMuscleLength controller, Cyclic drivers. -->
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0"
 TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
 DistanceTravelledBodyID="Forearm" FitnessType="DistanceTravelled"/>
<BODY ID="Base" Mass="2" MOI="0.02 0.02 0.002 0 0 0" Position="World 0 0 1"
 Quaternion="World 1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="Forearm" Mass="1" MOI="0.0004 0.0075 0.0075 0 0 0" Position="World 0.15 0 1"
 Quaternion="World 1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT Type="Hinge" ID="Shoulder" Body1ID="World" Body2ID="Base" HingeAnchor="World 0 0 1.3"
 HingeAxis="World 0 1 0" ParamLoStop="-1000" ParamHiStop="1000"/>
<JOINT Type="Hinge" ID="Elbow" Body1ID="Base" Body2ID="Forearm" HingeAnchor="World 0 0 1"
 HingeAxis="World 0 1 0" StartAngleReference="0" ParamLoStop="-80d" ParamHiStop="80d"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 0.25" InsertionBodyID="Forearm" Insertion="Forearm -0.1 0 0" PCA="0.0004"
 FibreLength="0.25" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<MUSCLE ID="Extended" Type="MinettiAlexanderExtended" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0.02 0 0.2" InsertionBodyID="Forearm" Insertion="Forearm -0.08 0 0" PCA="0.0003"
 FibreLength="0.2" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17" TendonLength="-1"
 SerialStrainAtFmax="0.06" ParallelStrainAtFmax="0.6" ActivationKinetics="true"/>
<MUSCLE ID="Complete" Type="MinettiAlexanderComplete" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base -0.02 0 0.22" InsertionBodyID="Forearm" Insertion="Forearm -0.12 0 0" PCA="0.0003"
 FibreLength="0.2" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17" TendonLength="-1"
 SerialStrainAtFmax="0.06" ParallelStrainAtFmax="0.6" Width="0.8" SerialStrainRateAtFmax="1"
 ParallelStrainRateAtFmax="1" SerialStrainModel="Linear" ParallelStrainModel="Square"
 ActivationKinetics="true" FastTwitchProportion="0.5" TActivationA="0.08" TActivationB="-0.0235"
 TDeactivationA="0.09" TDeactivationB="-0.028"/>
<MUSCLE ID="UGM" Type="UmbergerGerritsenMartin" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 -0.23" InsertionBodyID="Forearm" Insertion="Forearm -0.1 0 0" PCA="0.0003"
 FibreLength="0.2" TendonLength="0.03" SerialStrainModel="Linear" SerialStrainAtFmax="0.06"
 ParallelStrainModel="Square" ParallelStrainAtFmax="0.6" ForcePerUnitArea="300000"
 VMaxFactor="12" MuscleDensity="1060" FastTwitchProportion="0.5" Width="0.5" Aerobic="false"
 AllowReverseWork="false"/>
<MUSCLE ID="Spring" Type="DampedSpring" Strap="TwoPoint" OriginBodyID="Base"
 Origin="Base 0 0 -0.2" InsertionBodyID="Forearm" Insertion="Forearm 0.1 0 0"
 UnloadedLength="0.3" SpringConstant="1000000" Area="0.0001" Damping="10000"/>
<CONTROLLER ID="Hold" Type="PIDMuscleLength" MuscleID="Flexor" NominalLength="0.25" Kp="0.002"
 Ki="0.01" Kd="0.001"/>
<DRIVER ID="HoldTarget" Type="Cyclic" Target="Hold" DurationValuePairs="0.013 0.96 0.021 1.02 0.017 0.99"
 LinearInterpolation="true"/>
<DRIVER ID="ExtendedDrive" Type="Cyclic" Target="Extended" DurationValuePairs="0.011 0.1 0.023 0.7 0.019 0.3"/>
<DRIVER ID="CompleteDrive" Type="Cyclic" Target="Complete"
 DurationValuePairs="0.017 0.05 0.013 0.8 0.021 0.4" LinearInterpolation="true"/>
<DRIVER ID="UGMDrive" Type="Cyclic" Target="UGM" DurationValuePairs="0.019 0.6 0.016 0.05 0.012 0.3"
 PhaseDelay="0.3"/>
<DRIVER ID="SpringDrive" Type="Cyclic" Target="Spring" DurationValuePairs="0.02 1 0.03 0.5"/>
</GAITSYMODE>

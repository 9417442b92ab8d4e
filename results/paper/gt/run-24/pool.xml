<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="111.99015706934188" recorded_fitness="85.08824234893275" label="from /work/main/results/paper/stage1/run-24/pool.xml: stage 1 generation 22; fitness: mean of 1 trials on the plain, trial seeds 4617319985906841328">
    <lrf orientation="36" range="179" threshold="32" />
    <horizontal>
      <div>
        <time />
        <sin>
          <mul>
            <sin>
              <sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sin>
            </sin>
            <add>
              <pi />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </add>
          </mul>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <sub>
          <time />
          <mul>
            <adf />
            <sub>
              <segment_id />
              <segment_id />
            </sub>
          </mul>
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="47.28259191079622" recorded_fitness="57.13385174175438" label="from /work/main/results/paper/stage1/run-24/pool.xml: stage 1 generation 24; fitness: mean of 1 trials on the plain, trial seeds 4617319985906841328">
    <lrf orientation="36" range="179" threshold="32" />
    <horizontal>
      <div>
        <time />
        <sin>
          <mul>
            <sin>
              <sin>
                <sub>
                  <time />
                  <segment_id />
                </sub>
              </sin>
            </sin>
            <add>
              <pi />
              <sub>
                <const value="1.1199019802335046" />
                <const value="1.5490502185661823" />
              </sub>
            </add>
          </mul>
        </sin>
      </div>
    </horizontal>
    <vertical>
      <mul>
        <adf />
        <sub>
          <time />
          <pi />
        </sub>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="45.728281835958065" recorded_fitness="58.3914414272738" label="from /work/main/results/paper/stage1/run-24/pool.xml: stage 1 generation 3; fitness: mean of 1 trials on the plain, trial seeds 4617319985906841328">
    <lrf orientation="33" range="31" threshold="127" />
    <horizontal>
      <sin>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </sin>
    </horizontal>
    <vertical>
      <sub>
        <sub>
          <segment_id />
          <segment_id />
        </sub>
        <sin>
          <adf />
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="90.0238097408732" label="from /work/main/results/paper/stage1/run-24/pool.xml: stage 1 generation 32; fitness: mean of 1 trials on the plain, trial seeds 4617319985906841328">
    <lrf orientation="61" range="90" threshold="127" />
    <horizontal>
      <mul>
        <div>
          <mul>
            <add>
              <mul>
                <pi />
                <sub>
                  <const value="1.1199019802335046" />
                  <const value="1.5490502185661823" />
                </sub>
              </mul>
              <mul>
                <sin>
                  <sin>
                    <sub>
                      <time />
                      <segment_id />
                    </sub>
                  </sin>
                </sin>
                <add>
                  <pi />
                  <sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                    <const value="1.5490502185661823" />
                  </sub>
                </add>
              </mul>
            </add>
            <segment_id />
          </mul>
          <pi />
        </div>
        <add>
          <sub>
            <sub>
              <pi />
              <pi />
            </sub>
            <mul>
              <segment_id />
              <add>
                <pi />
                <sub>
                  <sin>
                    <time />
                  </sin>
                  <const value="1.5490502185661823" />
                </sub>
              </add>
            </mul>
          </sub>
          <cos>
            <sin>
              <add>
                <sub>
                  <sub>
                    <pi />
                    <pi />
                  </sub>
                  <sub>
                    <sub>
                      <time />
                      <pi />
                    </sub>
                    <add>
                      <time />
                      <segment_id />
                    </add>
                  </sub>
                </sub>
                <cos>
                  <sub>
                    <time />
                    <segment_id />
                  </sub>
                </cos>
              </add>
            </sin>
          </cos>
        </add>
      </mul>
    </horizontal>
    <vertical>
      <mul>
        <add>
          <pi />
          <sub>
            <cos>
              <mul>
                <segment_id />
                <adf />
              </mul>
            </cos>
            <adf />
          </sub>
        </add>
        <cos>
          <sin>
            <sub>
              <add>
                <sub>
                  <pi />
                  <pi />
                </sub>
                <cos>
                  <time />
                </cos>
              </add>
              <adf />
            </sub>
          </sin>
        </cos>
      </mul>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="70.58345143241822" label="from /work/main/results/paper/stage1/run-24/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 4617319985906841328">
    <lrf orientation="61" range="90" threshold="127" />
    <horizontal>
      <mul>
        <mul>
          <sub>
            <const value="1.1199019802335046" />
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </sub>
          <sub>
            <const value="1.1199019802335046" />
            <const value="1.5490502185661823" />
          </sub>
        </mul>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <sub>
              <pi />
              <add>
                <mul>
                  <time />
                  <sub>
                    <time />
                    <adf />
                  </sub>
                </mul>
                <cos>
                  <sin>
                    <mul>
                      <segment_id />
                      <sub>
                        <pi />
                        <pi />
                      </sub>
                    </mul>
                  </sin>
                </cos>
              </add>
            </sub>
            <pi />
          </sub>
        </cos>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
    </vertical>
  </genome>
  <genome version="2" fitness="0" recorded_fitness="67.261829120893" label="from /work/main/results/paper/stage1/run-24/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 4617319985906841328">
    <lrf orientation="61" range="90" threshold="127" />
    <horizontal>
      <mul>
        <mul>
          <sub>
            <const value="1.1199019802335046" />
            <sub>
              <const value="1.1199019802335046" />
              <const value="1.5490502185661823" />
            </sub>
          </sub>
          <sub>
            <const value="1.1199019802335046" />
            <const value="1.5490502185661823" />
          </sub>
        </mul>
        <sin>
          <add>
            <time />
            <segment_id />
          </add>
        </sin>
      </mul>
    </horizontal>
    <vertical>
      <sub>
        <cos>
          <sub>
            <sub>
              <pi />
              <add>
                <cos>
                  <time />
                </cos>
                <cos>
                  <sin>
                    <mul>
                      <segment_id />
                      <adf />
                    </mul>
                  </sin>
                </cos>
              </add>
            </sub>
            <pi />
          </sub>
        </cos>
        <sin>
          <sin>
            <adf />
          </sin>
        </sin>
      </sub>
    </vertical>
  </genome>
</genomes>
